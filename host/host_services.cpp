// The C host-services table: each entry recovers its PluginInstance from the opaque pointer and
// never lets a C++ exception cross into plugin code.
#include <spdlog/spdlog.h>

#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <string_view>

#include "plugin_instance.hpp"

namespace cubsim::host {

namespace {

PluginInstance& of(void* host) {
  return *static_cast<PluginInstance*>(host);
}

void log(void* host, int32_t level, const char* message) {
  const std::string& who = of(host).spec().instance;
  const char* text = message ? message : "";
  switch (level) {
    case CUBSIM_LOG_DEBUG:
      spdlog::debug("[{}] {}", who, text);
      break;
    case CUBSIM_LOG_INFO:
      spdlog::info("[{}] {}", who, text);
      break;
    case CUBSIM_LOG_WARN:
      spdlog::warn("[{}] {}", who, text);
      break;
    default:
      spdlog::error("[{}] {}", who, text);
      break;
  }
}

int32_t open_port(void* host, const char* name, int32_t type, int32_t direction) {
  PluginInstance& self = of(host);
  try {
    if (name == nullptr) throw std::invalid_argument("a port needs a name");
    return self.context().bus.open(name, type, direction, self.spec().instance);
  } catch (const std::exception& e) {
    spdlog::error("[{}] {}", self.spec().instance, e.what());
    return -1;
  }
}

int32_t publish(void* host, int32_t port, const void* payload) {
  PluginInstance& self = of(host);
  try {
    self.context().bus.publish(port, payload, self.context().sim_time);
    return CUBSIM_OK;
  } catch (const std::exception& e) {
    spdlog::error("[{}] {}", self.spec().instance, e.what());
    return CUBSIM_ERROR;
  }
}

int32_t read(void* host, int32_t port, const cubsim_message** out) {
  const cubsim_message* message = of(host).context().bus.read(port);
  if (out) *out = message;
  return message ? 1 : 0;
}

const char* param(void* host, const char* name) {
  return of(host).param(name);
}
const char* instance_name(void* host) {
  return of(host).spec().instance.c_str();
}
double sim_time(void* host) {
  return of(host).context().sim_time;
}
uint64_t random_u64(void* host) {
  return of(host).random().next_u64();
}
double random_uniform(void* host) {
  return of(host).random().uniform();
}
double random_normal(void* host) {
  return of(host).random().normal();
}

const cubsim_scene* scene(void* host) {
  const Scene* s = of(host).context().scene;
  return s ? &s->c() : nullptr;
}
int32_t find_body(void* host, const char* name) {
  const Scene* s = of(host).context().scene;
  return s && name ? s->find_body(name) : -1;
}
int32_t find_joint(void* host, const char* name) {
  const Scene* s = of(host).context().scene;
  return s && name ? s->find_joint(name) : -1;
}

PluginInstance* physics_of(void* host) {
  return of(host).context().physics;
}

int32_t body_pose(void* host, int32_t body, double pose[CUBSIM_POSE_SIZE]) {
  PluginInstance* physics = physics_of(host);
  if (physics == nullptr || physics->self() == nullptr) return CUBSIM_NOT_SUPPORTED;
  return physics->descriptor().physics->body_pose(physics->self(), body, pose);
}
int32_t body_velocity(void* host, int32_t body, double linear[3], double angular[3]) {
  PluginInstance* physics = physics_of(host);
  if (physics == nullptr || physics->self() == nullptr) return CUBSIM_NOT_SUPPORTED;
  return physics->descriptor().physics->body_velocity(physics->self(), body, linear, angular);
}
int32_t joint_state(void* host, int32_t joint, double* q, double* v, double* e) {
  PluginInstance* physics = physics_of(host);
  if (physics == nullptr || physics->self() == nullptr) return CUBSIM_NOT_SUPPORTED;
  return physics->descriptor().physics->joint_state(physics->self(), joint, q, v, e);
}

int32_t port_readers(void* host, int32_t port) {
  return of(host).context().bus.readers(port);
}

int32_t place_body(void* host, int32_t body, const double pose[CUBSIM_POSE_SIZE]) {
  PluginInstance* physics = physics_of(host);
  if (physics == nullptr || physics->self() == nullptr) return CUBSIM_NOT_SUPPORTED;
  const Scene* s = of(host).context().scene;
  if (s == nullptr || pose == nullptr || body < 0 ||
      static_cast<uint32_t>(body) >= s->c().body_count)
    return CUBSIM_BAD_ARGUMENT;
  const cubsim_body& b = s->c().bodies[body];
  if (std::string_view(b.name) != std::string_view(b.link)) return CUBSIM_BAD_ARGUMENT;
  for (int i = 0; i < CUBSIM_POSE_SIZE; ++i)
    if (!std::isfinite(pose[i])) return CUBSIM_BAD_ARGUMENT;
  return physics->descriptor().physics->set_body_pose(physics->self(), body, pose);
}

int32_t report(void* host, const char* key, const char* value_json) {
  PluginInstance& self = of(host);
  try {
    if (key == nullptr || *key == '\0') throw std::invalid_argument("a metric needs a key");
    self.context().metrics[self.spec().instance][key] =
        nlohmann::json::parse(value_json ? value_json : "null");
    return CUBSIM_OK;
  } catch (const std::exception& e) {
    spdlog::error("[{}] metric '{}' is not valid JSON: {}", self.spec().instance, key ? key : "",
                  e.what());
    return CUBSIM_ERROR;
  }
}

const char* output_dir(void* host) {
  try {
    return of(host).output_dir().c_str();
  } catch (const std::exception& e) {
    spdlog::error("cannot create the output folder: {}", e.what());
    return ".";
  }
}

void request_stop(void* host, int32_t failed, const char* reason) {
  RunContext& context = of(host).context();
  if (context.stop_requested && context.stop_failed) return;  // keep the first failure
  context.stop_requested = true;
  context.stop_failed = failed != 0;
  context.stop_reason = of(host).spec().instance + ": " + (reason ? reason : "");
}

}  // namespace

cubsim_host_services make_host_services(PluginInstance& instance) {
  cubsim_host_services s{};
  s.size = sizeof(s);
  s.host = &instance;
  s.log = &log;
  s.open_port = &open_port;
  s.publish = &publish;
  s.read = &read;
  s.param = &param;
  s.instance_name = &instance_name;
  s.sim_time = &sim_time;
  s.random_u64 = &random_u64;
  s.random_uniform = &random_uniform;
  s.random_normal = &random_normal;
  s.scene = &scene;
  s.find_body = &find_body;
  s.body_pose = &body_pose;
  s.body_velocity = &body_velocity;
  s.find_joint = &find_joint;
  s.joint_state = &joint_state;
  s.report = &report;
  s.output_dir = &output_dir;
  s.request_stop = &request_stop;
  s.place_body = &place_body;
  s.port_readers = &port_readers;
  return s;
}

}  // namespace cubsim::host
