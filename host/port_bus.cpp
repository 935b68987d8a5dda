#include "port_bus.hpp"

#include <algorithm>
#include <stdexcept>

namespace cubsim::host {

const char* message_type_name(int32_t type) {
  switch (type) {
    case CUBSIM_MSG_VECTOR:
      return "vector";
    case CUBSIM_MSG_IMAGE:
      return "image";
    case CUBSIM_MSG_AUDIO:
      return "audio";
    case CUBSIM_MSG_TEXT:
      return "text";
    case CUBSIM_MSG_JOINT_STATE:
      return "joint_state";
    case CUBSIM_MSG_JOINT_COMMAND:
      return "joint_command";
    case CUBSIM_MSG_CONTACTS:
      return "contacts";
    case CUBSIM_MSG_POSES:
      return "poses";
    default:
      return "unknown";
  }
}

namespace {
void check_port_name(const std::string& name) {
  if (name.size() < 2 || name[0] != '/' || name.back() == '/' ||
      name.find_first_of(" \t\n\"'") != std::string::npos)
    throw std::invalid_argument("port name '" + name +
                                "' is malformed: use /robot/part/what, e.g. /icub/left_arm/state");
}
// Once per instance: a hot-swapped instance reopens its ports under the same name.
void note_user(std::vector<std::string>& users, const std::string& who) {
  if (std::find(users.begin(), users.end(), who) == users.end()) users.push_back(who);
}
}  // namespace

int32_t PortBus::open(const std::string& name, int32_t type, int32_t direction,
                      const std::string& who) {
  check_port_name(name);
  if (std::string(message_type_name(type)) == "unknown")
    throw std::invalid_argument("port " + name + ": unknown message type " + std::to_string(type));
  for (size_t i = 0; i < ports_.size(); ++i) {
    Port& port = *ports_[i];
    if (port.name != name) continue;
    if (port.type != type)
      throw std::invalid_argument("port " + name + " carries " + message_type_name(port.type) +
                                  " messages; " + who + " opened it for " +
                                  message_type_name(type));
    note_user(direction == CUBSIM_PORT_OUT ? port.publishers : port.readers, who);
    return static_cast<int32_t>(i);
  }
  auto port = std::make_unique<Port>();
  port->name = name;
  port->type = type;
  note_user(direction == CUBSIM_PORT_OUT ? port->publishers : port->readers, who);
  ports_.push_back(std::move(port));
  return static_cast<int32_t>(ports_.size() - 1);
}

void PortBus::publish(int32_t handle, const void* payload, double stamp) {
  if (!valid(handle)) throw std::invalid_argument("publish on an unknown port handle");
  Port& port = *ports_[static_cast<size_t>(handle)];
  port.latest.assign(port.type, payload);
  port.has_message = true;
  port.envelope = {sizeof(cubsim_message), port.type, ++port.sequence, stamp,
                   port.latest.payload()};
}

const cubsim_message* PortBus::read(int32_t handle) const {
  if (!valid(handle)) return nullptr;
  const Port& port = *ports_[static_cast<size_t>(handle)];
  return port.has_message ? &port.envelope : nullptr;
}

const Port* PortBus::find(const std::string& name) const {
  for (const auto& port : ports_)
    if (port->name == name) return port.get();
  return nullptr;
}

int32_t PortBus::readers(int32_t handle) const {
  if (!valid(handle)) return -1;
  const Port& port = *ports_[handle];
  const bool recorded = images_recorded && port.type == CUBSIM_MSG_IMAGE;
  return static_cast<int32_t>(port.readers.size()) + (recorded ? 1 : 0);
}

}  // namespace cubsim::host
