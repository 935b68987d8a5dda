// A minimal in-memory host for driving the physics_ode plugin through its C ABI: ports with
// latest-value semantics, parameters, sim time, a random stream and report storage.
#pragma once

#include <cubsim/cubsim.h>

#include <array>
#include <cubsim/messages.hpp>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace cubsim::test {

using Pose = std::array<double, CUBSIM_POSE_SIZE>;

class PhysicsHarness {
 public:
  // params as a world file would give them (e.g. {"step", "0.001"}).
  explicit PhysicsHarness(
      std::initializer_list<std::pair<const std::string, std::string>> params = {});
  ~PhysicsHarness();
  PhysicsHarness(const PhysicsHarness&) = delete;
  PhysicsHarness& operator=(const PhysicsHarness&) = delete;

  // create + configure; throws std::runtime_error with the plugin's message on failure.
  void configure();
  // configure (if not yet) + build + start. The scene must outlive the harness.
  void build(const cubsim_scene& scene);
  // count physics steps of the configured step; throws with the plugin's message.
  void step(int count = 1);
  void stop();

  double time() const { return time_; }
  double dt() const { return step_; }
  Pose body_pose(int32_t body);
  void joint_state(int32_t joint, double* position, double* velocity, double* effort);

  std::vector<uint8_t> save_state();
  void load_state(const std::vector<uint8_t>& state);  // throws with the plugin's message

  template <typename Payload>
  void publish(const std::string& port, const Payload& message) {
    const auto view = message.view();
    publish_raw(port, Payload::kType, &view.c);
  }
  template <typename Payload>
  std::optional<Payload> latest(const std::string& port) const {
    const auto* slot = find_port(port);
    if (slot == nullptr || slot->sequence == 0) return std::nullopt;
    return Payload::from(*static_cast<const typename Payload::CType*>(slot->envelope.payload));
  }
  bool has_port(const std::string& port) const { return find_port(port) != nullptr; }
  std::vector<std::string> port_names() const;

  const std::map<std::string, std::string>& reports() const { return reports_; }
  const std::vector<std::string>& log() const { return log_; }
  // Parameters given but never read by the plugin.
  std::vector<std::string> unread_params() const;

 private:
  struct Port {
    std::string name;
    int32_t type = 0;
    uint64_t sequence = 0;
    std::shared_ptr<void> owned;  // the message copy
    std::shared_ptr<void> view;   // its C view
    cubsim_message envelope{};
  };

  void check(int32_t status, const char* what);
  const Port* find_port(const std::string& name) const;
  int32_t open(const char* name, int32_t type);
  int32_t publish_to(int32_t port, const void* payload);
  void publish_raw(const std::string& port, int32_t type, const void* payload);
  template <typename Payload>
  void store(Port& port, const void* payload);

  static cubsim_host_services make_services(PhysicsHarness* self);

  const cubsim_plugin_descriptor* descriptor_;
  cubsim_host_services services_;
  void* instance_ = nullptr;
  bool built_ = false, stopped_ = false;
  std::map<std::string, std::string> params_;
  std::set<std::string> read_params_;
  std::vector<Port> ports_;
  std::map<std::string, std::string> reports_;
  std::vector<std::string> log_;
  const cubsim_scene* scene_ = nullptr;
  double time_ = 0, step_ = 0.001;
  std::mt19937_64 random_{1};
};

// A body's constant acceleration along a path (`along(from, to)`: the distance travelled from one
// pose to the other), from its poses at three instants `steps` apart: s2 - 2 s1 = a T^2.
struct Travel {
  double acceleration;
  double distance;  // from the first pose to the last
};
template <typename Along>
Travel measured_travel(PhysicsHarness& harness, int32_t body, int steps, Along along) {
  const Pose p0 = harness.body_pose(body);
  harness.step(steps);
  const Pose p1 = harness.body_pose(body);
  harness.step(steps);
  const double s1 = along(p0, p1), s2 = along(p0, harness.body_pose(body));
  const double interval = steps * harness.dt();
  return {(s2 - 2 * s1) / (interval * interval), s2};
}

}  // namespace cubsim::test
