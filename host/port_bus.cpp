#include "port_bus.hpp"

#include <cstring>
#include <stdexcept>

namespace cubsim::host {

const char* message_type_name(int32_t type) {
  switch (type) {
    case CUBSIM_MSG_VECTOR: return "vector";
    case CUBSIM_MSG_IMAGE: return "image";
    case CUBSIM_MSG_AUDIO: return "audio";
    case CUBSIM_MSG_TEXT: return "text";
    case CUBSIM_MSG_JOINT_STATE: return "joint_state";
    case CUBSIM_MSG_JOINT_COMMAND: return "joint_command";
    case CUBSIM_MSG_CONTACTS: return "contacts";
    case CUBSIM_MSG_POSES: return "poses";
    default: return "unknown";
  }
}

namespace {
void require_size(uint32_t got, size_t needed, const char* what) {
  if (got < needed)
    throw std::invalid_argument(std::string("a ") + what + " message has size " +
                                std::to_string(got) + ", smaller than the ABI's " +
                                std::to_string(needed));
}
}  // namespace

StoredMessage::StoredMessage(int32_t type, const void* payload) {
  if (payload == nullptr) throw std::invalid_argument("publish with a null payload");
  switch (type) {
    case CUBSIM_MSG_VECTOR: copy_vector(*static_cast<const cubsim_vector*>(payload)); break;
    case CUBSIM_MSG_IMAGE: copy_image(*static_cast<const cubsim_image*>(payload)); break;
    case CUBSIM_MSG_AUDIO: copy_audio(*static_cast<const cubsim_audio*>(payload)); break;
    case CUBSIM_MSG_TEXT: copy_text(*static_cast<const cubsim_text*>(payload)); break;
    case CUBSIM_MSG_JOINT_STATE: copy_joint_state(*static_cast<const cubsim_joint_state*>(payload)); break;
    case CUBSIM_MSG_JOINT_COMMAND:
      copy_joint_command(*static_cast<const cubsim_joint_command*>(payload));
      break;
    case CUBSIM_MSG_CONTACTS: copy_contacts(*static_cast<const cubsim_contacts*>(payload)); break;
    case CUBSIM_MSG_POSES: copy_poses(*static_cast<const cubsim_poses*>(payload)); break;
    default: throw std::invalid_argument("unknown message type " + std::to_string(type));
  }
}

const char* StoredMessage::keep(const char* text) {
  if (text == nullptr) return nullptr;
  strings_.emplace_back(text);
  return strings_.back().c_str();
}

template <typename T>
const T* StoredMessage::copy_array(const T* data, size_t count) {
  if (data == nullptr || count == 0) return nullptr;
  blobs_.emplace_back(count * sizeof(T));
  std::memcpy(blobs_.back().data(), data, count * sizeof(T));
  return reinterpret_cast<const T*>(blobs_.back().data());
}

const char* const* StoredMessage::copy_names(const char* const* names, uint32_t count) {
  if (names == nullptr) return nullptr;
  std::vector<const char*> table;
  table.reserve(count);
  for (uint32_t i = 0; i < count; ++i) table.push_back(keep(names[i] ? names[i] : ""));
  name_tables_.push_back(std::move(table));
  return name_tables_.back().data();
}

void StoredMessage::copy_vector(const cubsim_vector& m) {
  require_size(m.size, sizeof(cubsim_vector), "vector");
  c_.vector = m;
  c_.vector.values = copy_array(m.values, m.count);
  c_.vector.names = copy_names(m.names, m.count);
  payload_ = &c_.vector;
}

void StoredMessage::copy_image(const cubsim_image& m) {
  require_size(m.size, sizeof(cubsim_image), "image");
  if (m.stride < m.width * m.channels)
    throw std::invalid_argument("an image's stride is smaller than width * channels");
  c_.image = m;
  c_.image.pixels = copy_array(m.pixels, static_cast<size_t>(m.stride) * m.height);
  payload_ = &c_.image;
}

void StoredMessage::copy_audio(const cubsim_audio& m) {
  require_size(m.size, sizeof(cubsim_audio), "audio");
  c_.audio = m;
  c_.audio.samples = copy_array(m.samples, m.count);
  payload_ = &c_.audio;
}

void StoredMessage::copy_text(const cubsim_text& m) {
  require_size(m.size, sizeof(cubsim_text), "text");
  c_.text = m;
  c_.text.text = copy_array(m.text, m.length);
  if (c_.text.text == nullptr) c_.text.text = "";
  payload_ = &c_.text;
}

void StoredMessage::copy_joint_state(const cubsim_joint_state& m) {
  require_size(m.size, sizeof(cubsim_joint_state), "joint state");
  c_.joint_state = m;
  c_.joint_state.names = copy_names(m.names, m.count);
  c_.joint_state.position = copy_array(m.position, m.count);
  c_.joint_state.velocity = copy_array(m.velocity, m.count);
  c_.joint_state.effort = copy_array(m.effort, m.count);
  payload_ = &c_.joint_state;
}

void StoredMessage::copy_joint_command(const cubsim_joint_command& m) {
  require_size(m.size, sizeof(cubsim_joint_command), "joint command");
  c_.joint_command = m;
  c_.joint_command.names = copy_names(m.names, m.count);
  c_.joint_command.modes = copy_array(m.modes, m.count);
  c_.joint_command.values = copy_array(m.values, m.count);
  c_.joint_command.ref_speed = copy_array(m.ref_speed, m.count);
  payload_ = &c_.joint_command;
}

void StoredMessage::copy_contacts(const cubsim_contacts& m) {
  require_size(m.size, sizeof(cubsim_contacts), "contacts");
  contact_items_.assign(m.contacts, m.contacts + (m.contacts ? m.count : 0));
  for (auto& item : contact_items_) {
    item.body_a = keep(item.body_a);
    item.body_b = keep(item.body_b);
  }
  c_.contacts = m;
  c_.contacts.contacts = contact_items_.data();
  c_.contacts.count = static_cast<uint32_t>(contact_items_.size());
  payload_ = &c_.contacts;
}

void StoredMessage::copy_poses(const cubsim_poses& m) {
  require_size(m.size, sizeof(cubsim_poses), "poses");
  c_.poses = m;
  c_.poses.names = copy_names(m.names, m.count);
  c_.poses.poses = copy_array(m.poses, static_cast<size_t>(m.count) * CUBSIM_POSE_SIZE);
  payload_ = &c_.poses;
}

}  // namespace cubsim::host

namespace cubsim::host {

namespace {
void check_port_name(const std::string& name) {
  if (name.size() < 2 || name[0] != '/' || name.back() == '/' ||
      name.find_first_of(" \t\n\"'") != std::string::npos)
    throw std::invalid_argument("port name '" + name +
                                "' is malformed: use /robot/part/what, e.g. /icub/left_arm/state");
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
    (direction == CUBSIM_PORT_OUT ? port.publishers : port.readers).push_back(who);
    return static_cast<int32_t>(i);
  }
  auto port = std::make_unique<Port>();
  port->name = name;
  port->type = type;
  (direction == CUBSIM_PORT_OUT ? port->publishers : port->readers).push_back(who);
  ports_.push_back(std::move(port));
  return static_cast<int32_t>(ports_.size() - 1);
}

void PortBus::publish(int32_t handle, const void* payload, double stamp) {
  if (!valid(handle)) throw std::invalid_argument("publish on an unknown port handle");
  Port& port = *ports_[static_cast<size_t>(handle)];
  port.latest = std::make_shared<const StoredMessage>(port.type, payload);
  port.envelope = {sizeof(cubsim_message), port.type, ++port.sequence, stamp,
                   port.latest->payload()};
}

const cubsim_message* PortBus::read(int32_t handle) const {
  if (!valid(handle)) return nullptr;
  const Port& port = *ports_[static_cast<size_t>(handle)];
  return port.latest ? &port.envelope : nullptr;
}

const Port* PortBus::find(const std::string& name) const {
  for (const auto& port : ports_)
    if (port->name == name) return port.get();
  return nullptr;
}

}  // namespace cubsim::host
