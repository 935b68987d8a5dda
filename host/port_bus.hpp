// The port bus: named, typed channels with latest-value semantics, sequence numbers and sim-time
// stamps. A publish deep-copies the payload so that the publisher's buffers may change at once.
#pragma once

#include <cubsim/cubsim.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "stored_message.hpp"

namespace cubsim::host {

struct Port {
  std::string name;
  int32_t type = 0;
  uint64_t sequence = 0;
  bool has_message = false;
  StoredMessage latest;  // reused by every publish: the ABI lets readers hold it for one callback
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
  bool valid(int32_t handle) const {
    return handle >= 0 && handle < static_cast<int32_t>(ports_.size());
  }
  // The port's consumers: its reading plugins, plus the recorder for an image port while images
  // are recorded. -1 for an unknown handle.
  int32_t readers(int32_t handle) const;

  bool images_recorded = false;  // set by cubsim run --record

 private:
  std::vector<std::unique_ptr<Port>> ports_;
};

const char* message_type_name(int32_t type);

}  // namespace cubsim::host
