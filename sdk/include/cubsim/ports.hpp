// Typed port handles over the host's port bus (latest value, sequence numbers, sim-time stamps).
#ifndef CUBSIM_PORTS_HPP
#define CUBSIM_PORTS_HPP

#include <cubsim/cubsim.h>

#include <cstdint>
#include <cubsim/host.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace cubsim {

namespace detail {
inline int32_t open_port(Host& host, const std::string& name, int32_t type, int32_t direction) {
  const cubsim_host_services* s = host.services();
  const int32_t id = s->open_port(s->host, name.c_str(), type, direction);
  if (id < 0) throw std::runtime_error("cannot open port " + name + " (see the log for why)");
  return id;
}
}  // namespace detail

template <typename Payload>
class Output {
 public:
  Output() = default;
  Output(Host& host, const std::string& name)
      : host_(&host),
        name_(name),
        id_(detail::open_port(host, name, Payload::kType, CUBSIM_PORT_OUT)) {}

  void publish(const Payload& message) const { publish_c(message.view().c); }
  // Publishes a message already in its C form, for hot paths that keep their own buffers; its
  // arrays need only live until this returns (the host copies them).
  void publish_c(const typename Payload::CType& message) const {
    const cubsim_host_services* s = host_->services();
    if (s->publish(s->host, id_, &message) != CUBSIM_OK)
      throw std::runtime_error("publish on " + name_ + " failed");
  }
  const std::string& name() const { return name_; }
  bool is_open() const { return host_ != nullptr; }
  // Whether anything consumes this port now (a plugin reads it or the host records it).
  bool has_readers() const { return host_ != nullptr && host_->port_readers(id_) > 0; }

 private:
  Host* host_ = nullptr;
  std::string name_;
  int32_t id_ = -1;
};

// A message as read: its payload converted to the owning type, with sequence and stamp.
template <typename Payload>
struct Received {
  Payload payload;
  uint64_t sequence = 0;
  double stamp = 0;
};

template <typename Payload>
class Input {
 public:
  Input() = default;
  Input(Host& host, const std::string& name)
      : host_(&host),
        name_(name),
        id_(detail::open_port(host, name, Payload::kType, CUBSIM_PORT_IN)) {}

  // The raw envelope, valid until the calling callback returns; nullptr before any publish.
  const cubsim_message* peek() const {
    const cubsim_host_services* s = host_->services();
    const cubsim_message* m = nullptr;
    return s->read(s->host, id_, &m) == 1 ? m : nullptr;
  }
  // The latest message, or nothing before the first publish.
  std::optional<Received<Payload>> latest() const {
    const cubsim_message* m = peek();
    if (m == nullptr) return std::nullopt;
    return Received<Payload>{
        Payload::from(*static_cast<const typename Payload::CType*>(m->payload)), m->sequence,
        m->stamp};
  }
  // The latest message only if it is newer than the last one taken through this handle.
  std::optional<Received<Payload>> take_new() {
    const cubsim_message* m = peek();
    if (m == nullptr || m->sequence == last_taken_) return std::nullopt;
    last_taken_ = m->sequence;
    return latest();
  }
  const std::string& name() const { return name_; }
  bool is_open() const { return host_ != nullptr; }

 private:
  Host* host_ = nullptr;
  std::string name_;
  int32_t id_ = -1;
  uint64_t last_taken_ = 0;
};

}  // namespace cubsim

#endif  // CUBSIM_PORTS_HPP
