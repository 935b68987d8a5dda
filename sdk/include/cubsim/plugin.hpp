// Header-only C++ wrapper over the cubsim C ABI (cubsim.h).
//
// Derive from cubsim::Plugin (or cubsim::PhysicsPlugin), override what you need, and export
// the class with one line:
//
//   CUBSIM_PLUGIN(MyPlugin, "my_plugin", "1.0.0", CUBSIM_KIND_COGNITIVE, "what it does")
//
// Exceptions thrown from any override are caught at the ABI boundary and become CUBSIM_ERROR
// with the exception's message available to the host through last_error.
#ifndef CUBSIM_PLUGIN_HPP
#define CUBSIM_PLUGIN_HPP

#include <cubsim/cubsim.h>

#include <cubsim/host.hpp>
#include <cubsim/messages.hpp>
#include <cubsim/ports.hpp>
#include <cubsim/state.hpp>

#include <exception>
#include <string>
#include <type_traits>
#include <vector>

namespace cubsim {

class Plugin {
 public:
  explicit Plugin(const cubsim_host_services* services) : host_(services) {}
  virtual ~Plugin() = default;
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  // Read parameters and open ports here.
  virtual void configure() {}
  virtual void start() {}
  virtual void step(double /*sim_time*/, double /*dt*/) {}
  // Everything needed to continue exactly where this instance is (hot swap).
  virtual std::vector<uint8_t> save_state() { return {}; }
  virtual void load_state(const std::vector<uint8_t>& /*state*/) {}
  virtual void stop() {}

  Host& host() { return host_; }

  // Typed parameters with defaults; a malformed value throws with the parameter's name.
  template <typename T>
  T param(const char* name, const T& fallback) {
    return host_.param<T>(name, fallback);
  }
  template <typename T>
  T required_param(const char* name) {
    return host_.required_param<T>(name);
  }

  template <typename Payload>
  Output<Payload> output(const std::string& name) {
    return Output<Payload>(host_, name);
  }
  template <typename Payload>
  Input<Payload> input(const std::string& name) {
    return Input<Payload>(host_, name);
  }

 private:
  Host host_;
};

// A physics backend: the host also calls these through cubsim_physics_api.
class PhysicsPlugin : public Plugin {
 public:
  using Plugin::Plugin;
  virtual void build(const cubsim_scene& scene) = 0;
  virtual void body_pose(int32_t body, double pose[CUBSIM_POSE_SIZE]) = 0;
  virtual void body_velocity(int32_t body, double linear[3], double angular[3]) = 0;
  virtual void joint_state(int32_t joint, double* position, double* velocity, double* effort) = 0;
  virtual void set_body_pose(int32_t body, const double pose[CUBSIM_POSE_SIZE]) = 0;
};

namespace detail {

// One instance as the host sees it: the C++ object and its last error message.
struct Instance {
  Plugin* plugin = nullptr;
  std::string error;
};

inline std::string& create_error() {
  static std::string message;
  return message;
}

template <typename F>
int32_t guarded(void* self, F&& body) {
  auto* instance = static_cast<Instance*>(self);
  try {
    body(*instance->plugin);
    return CUBSIM_OK;
  } catch (const std::exception& e) {
    instance->error = e.what();
  } catch (...) {
    instance->error = "unknown exception";
  }
  return CUBSIM_ERROR;
}

template <typename T>
T& physics_of(Plugin& p) {
  return static_cast<T&>(p);
}

template <typename T>
struct Trampolines {
  static void* create(const cubsim_host_services* services) {
    try {
      auto* instance = new Instance();
      try {
        instance->plugin = new T(services);
      } catch (...) {
        delete instance;
        throw;
      }
      return instance;
    } catch (const std::exception& e) {
      create_error() = e.what();
    } catch (...) {
      create_error() = "unknown exception in constructor";
    }
    return nullptr;
  }
  static int32_t configure(void* s) {
    return guarded(s, [](Plugin& p) { p.configure(); });
  }
  static int32_t start(void* s) {
    return guarded(s, [](Plugin& p) { p.start(); });
  }
  static int32_t step(void* s, double t, double dt) {
    return guarded(s, [=](Plugin& p) { p.step(t, dt); });
  }
  static int32_t save_state(void* s, void* sink, cubsim_write_fn write) {
    return guarded(s, [=](Plugin& p) {
      const std::vector<uint8_t> bytes = p.save_state();
      if (write(sink, bytes.data(), bytes.size()) != CUBSIM_OK)
        throw std::runtime_error("the host refused the saved state");
    });
  }
  static int32_t load_state(void* s, const uint8_t* data, uint64_t size) {
    return guarded(s, [=](Plugin& p) { p.load_state(std::vector<uint8_t>(data, data + size)); });
  }
  static int32_t stop(void* s) {
    return guarded(s, [](Plugin& p) { p.stop(); });
  }
  static void destroy(void* s) {
    auto* instance = static_cast<Instance*>(s);
    try {
      delete instance->plugin;
    } catch (...) {  // a destructor must not take the host down
    }
    delete instance;
  }
  static const char* last_error(void* s) {
    if (s == nullptr) return create_error().c_str();
    return static_cast<Instance*>(s)->error.c_str();
  }

  static int32_t build(void* s, const cubsim_scene* scene) {
    return guarded(s, [=](Plugin& p) { physics_of<T>(p).build(*scene); });
  }
  static int32_t body_pose(void* s, int32_t body, double pose[CUBSIM_POSE_SIZE]) {
    return guarded(s, [=](Plugin& p) { physics_of<T>(p).body_pose(body, pose); });
  }
  static int32_t body_velocity(void* s, int32_t body, double linear[3], double angular[3]) {
    return guarded(s, [=](Plugin& p) { physics_of<T>(p).body_velocity(body, linear, angular); });
  }
  static int32_t joint_state(void* s, int32_t joint, double* q, double* v, double* e) {
    return guarded(s, [=](Plugin& p) { physics_of<T>(p).joint_state(joint, q, v, e); });
  }
  static int32_t set_body_pose(void* s, int32_t body, const double pose[CUBSIM_POSE_SIZE]) {
    return guarded(s, [=](Plugin& p) { physics_of<T>(p).set_body_pose(body, pose); });
  }
};

template <typename T>
const cubsim_plugin_descriptor* describe(const char* name, const char* version, int32_t kind,
                                         const char* description) {
  static_assert(std::is_base_of_v<Plugin, T>, "CUBSIM_PLUGIN needs a class derived from cubsim::Plugin");
  using Tr = Trampolines<T>;
  static const cubsim_physics_api physics = [] {
    cubsim_physics_api api{};
    api.size = sizeof(api);
    if constexpr (std::is_base_of_v<PhysicsPlugin, T>) {
      api.build = &Tr::build;
      api.body_pose = &Tr::body_pose;
      api.body_velocity = &Tr::body_velocity;
      api.joint_state = &Tr::joint_state;
      api.set_body_pose = &Tr::set_body_pose;
    }
    return api;
  }();
  static const cubsim_plugin_descriptor descriptor = [&] {
    cubsim_plugin_descriptor d{};
    d.size = sizeof(d);
    d.abi_major = CUBSIM_ABI_MAJOR;
    d.abi_minor = CUBSIM_ABI_MINOR;
    d.name = name;
    d.version = version;
    d.kind = kind;
    d.description = description;
    d.create = &Tr::create;
    d.configure = &Tr::configure;
    d.start = &Tr::start;
    d.step = &Tr::step;
    d.save_state = &Tr::save_state;
    d.load_state = &Tr::load_state;
    d.stop = &Tr::stop;
    d.destroy = &Tr::destroy;
    d.last_error = &Tr::last_error;
    d.physics = std::is_base_of_v<PhysicsPlugin, T> ? &physics : nullptr;
    return d;
  }();
  return &descriptor;
}

}  // namespace detail
}  // namespace cubsim

#define CUBSIM_PLUGIN(CLASS, NAME, VERSION, KIND, DESCRIPTION)                         \
  extern "C" CUBSIM_EXPORT const cubsim_plugin_descriptor* CUBSIM_ENTRY_POINT(void) { \
    return ::cubsim::detail::describe<CLASS>(NAME, VERSION, KIND, DESCRIPTION);       \
  }

#endif  // CUBSIM_PLUGIN_HPP
