// The port bus: named, typed channels with latest-value semantics, sequence numbers and sim-time
// stamps. A publish deep-copies the payload so that the publisher's buffers may change at once.
#pragma once

#include <cubsim/cubsim.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace cubsim::host {

// One message as the bus keeps it: owned copies of every array, and the C structs over them.
class StoredMessage {
 public:
  StoredMessage(int32_t type, const void* payload);
  const void* payload() const { return payload_; }

 private:
  void copy_vector(const cubsim_vector& m);
  void copy_image(const cubsim_image& m);
  void copy_audio(const cubsim_audio& m);
  void copy_text(const cubsim_text& m);
  void copy_joint_state(const cubsim_joint_state& m);
  void copy_joint_command(const cubsim_joint_command& m);
  void copy_contacts(const cubsim_contacts& m);
  void copy_poses(const cubsim_poses& m);
  const char* const* copy_names(const char* const* names, uint32_t count);
  const char* keep(const char* text);
  template <typename T>
  const T* copy_array(const T* data, size_t count);

  std::deque<std::string> strings_;  // deque: c_str() pointers stay valid as it grows
  std::vector<std::vector<const char*>> name_tables_;
  std::vector<std::vector<uint8_t>> blobs_;
  union {
    cubsim_vector vector;
    cubsim_image image;
    cubsim_audio audio;
    cubsim_text text;
    cubsim_joint_state joint_state;
    cubsim_joint_command joint_command;
    cubsim_contacts contacts;
    cubsim_poses poses;
  } c_{};
  std::vector<cubsim_contact> contact_items_;
  const void* payload_ = nullptr;
};

struct Port {
  std::string name;
  int32_t type = 0;
  uint64_t sequence = 0;
  std::shared_ptr<const StoredMessage> latest;
  cubsim_message envelope{};
  std::vector<std::string> publishers;  // instance names, for diagnostics
  std::vector<std::string> readers;
};

class PortBus {
 public:
  // The port's handle; throws std::invalid_argument when the name exists with another type or the
  // name is malformed.
  int32_t open(const std::string& name, int32_t type, int32_t direction, const std::string& who);
  void publish(int32_t handle, const void* payload, double stamp);
  // nullptr before the first publish.
  const cubsim_message* read(int32_t handle) const;

  const Port* find(const std::string& name) const;
  const std::vector<std::unique_ptr<Port>>& ports() const { return ports_; }
  bool valid(int32_t handle) const { return handle >= 0 && handle < static_cast<int32_t>(ports_.size()); }

 private:
  std::vector<std::unique_ptr<Port>> ports_;
};

const char* message_type_name(int32_t type);

}  // namespace cubsim::host
