#include "harness.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace cubsim::test {
namespace {

const cubsim_plugin_descriptor* load_plugin() {
  // Loaded once per process and never unloaded, as the host does.
  static const cubsim_plugin_descriptor* descriptor = [] {
    void* library = dlopen(CUBSIM_PHYSICS_ODE_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) throw std::runtime_error(std::string("dlopen: ") + dlerror());
    auto entry = reinterpret_cast<cubsim_entry_fn>(dlsym(library, CUBSIM_ENTRY_POINT_NAME));
    if (entry == nullptr) throw std::runtime_error("no entry point in " CUBSIM_PHYSICS_ODE_LIBRARY);
    return entry();
  }();
  return descriptor;
}

PhysicsHarness& self_of(void* host) {
  return *static_cast<PhysicsHarness*>(host);
}

}  // namespace

PhysicsHarness::PhysicsHarness(
    std::initializer_list<std::pair<const std::string, std::string>> params)
    : descriptor_(load_plugin()), services_(make_services(this)), params_(params) {
  if (const auto it = params_.find("step"); it != params_.end()) step_ = std::stod(it->second);
}

PhysicsHarness::~PhysicsHarness() {
  if (instance_ != nullptr) descriptor_->destroy(instance_);
}

void PhysicsHarness::check(int32_t status, const char* what) {
  if (status != CUBSIM_OK)
    throw std::runtime_error(std::string(what) + ": " + descriptor_->last_error(instance_));
}

void PhysicsHarness::configure() {
  if (instance_ != nullptr) return;
  instance_ = descriptor_->create(&services_);
  if (instance_ == nullptr) throw std::runtime_error(descriptor_->last_error(nullptr));
  check(descriptor_->configure(instance_), "configure");
}

void PhysicsHarness::build(const cubsim_scene& scene) {
  configure();
  scene_ = &scene;
  check(descriptor_->physics->build(instance_, &scene), "build");
  check(descriptor_->start(instance_), "start");
  built_ = true;
}

void PhysicsHarness::step(int count) {
  for (int i = 0; i < count; ++i) {
    check(descriptor_->step(instance_, time_, step_), "step");
    time_ += step_;
  }
}

void PhysicsHarness::stop() {
  if (stopped_) return;
  stopped_ = true;
  check(descriptor_->stop(instance_), "stop");
}

Pose PhysicsHarness::body_pose(int32_t body) {
  Pose pose{};
  check(descriptor_->physics->body_pose(instance_, body, pose.data()), "body_pose");
  return pose;
}

void PhysicsHarness::joint_state(int32_t joint, double* position, double* velocity,
                                 double* effort) {
  check(descriptor_->physics->joint_state(instance_, joint, position, velocity, effort),
        "joint_state");
}

std::vector<uint8_t> PhysicsHarness::save_state() {
  std::vector<uint8_t> bytes;
  auto sink = [](void* out, const void* data, uint64_t size) -> int32_t {
    const auto* p = static_cast<const uint8_t*>(data);
    static_cast<std::vector<uint8_t>*>(out)->insert(static_cast<std::vector<uint8_t>*>(out)->end(),
                                                    p, p + size);
    return CUBSIM_OK;
  };
  check(descriptor_->save_state(instance_, &bytes, sink), "save_state");
  return bytes;
}

void PhysicsHarness::load_state(const std::vector<uint8_t>& state) {
  check(descriptor_->load_state(instance_, state.data(), state.size()), "load_state");
}

std::vector<std::string> PhysicsHarness::port_names() const {
  std::vector<std::string> names;
  for (const Port& p : ports_) names.push_back(p.name);
  return names;
}

std::vector<std::string> PhysicsHarness::unread_params() const {
  std::vector<std::string> unread;
  for (const auto& [name, value] : params_)
    if (read_params_.count(name) == 0) unread.push_back(name);
  return unread;
}

const PhysicsHarness::Port* PhysicsHarness::find_port(const std::string& name) const {
  for (const Port& p : ports_)
    if (p.name == name) return &p;
  return nullptr;
}

int32_t PhysicsHarness::open(const char* name, int32_t type) {
  for (size_t i = 0; i < ports_.size(); ++i)
    if (ports_[i].name == name) return ports_[i].type == type ? static_cast<int32_t>(i) : -1;
  Port port;
  port.name = name;
  port.type = type;
  ports_.push_back(std::move(port));
  return static_cast<int32_t>(ports_.size() - 1);
}

template <typename Payload>
void PhysicsHarness::store(Port& port, const void* payload) {
  auto owned = std::make_shared<Payload>(
      Payload::from(*static_cast<const typename Payload::CType*>(payload)));
  auto view = std::make_shared<typename Payload::View>(owned->view());
  port.envelope = {sizeof(cubsim_message), port.type, ++port.sequence, time_, &view->c};
  port.owned = owned;
  port.view = view;
}

int32_t PhysicsHarness::publish_to(int32_t id, const void* payload) {
  if (id < 0 || static_cast<size_t>(id) >= ports_.size()) return CUBSIM_ERROR;
  Port& port = ports_[static_cast<size_t>(id)];
  switch (port.type) {
    case CUBSIM_MSG_VECTOR:
      store<Vector>(port, payload);
      break;
    case CUBSIM_MSG_JOINT_STATE:
      store<JointState>(port, payload);
      break;
    case CUBSIM_MSG_JOINT_COMMAND:
      store<JointCommand>(port, payload);
      break;
    case CUBSIM_MSG_CONTACTS:
      store<Contacts>(port, payload);
      break;
    case CUBSIM_MSG_POSES:
      store<Poses>(port, payload);
      break;
    default:
      return CUBSIM_ERROR;
  }
  return CUBSIM_OK;
}

void PhysicsHarness::publish_raw(const std::string& name, int32_t type, const void* payload) {
  const int32_t id = open(name.c_str(), type);
  if (id < 0 || publish_to(id, payload) != CUBSIM_OK)
    throw std::runtime_error("cannot publish on " + name);
}

cubsim_host_services PhysicsHarness::make_services(PhysicsHarness* self) {
  cubsim_host_services s{};
  s.size = sizeof(s);
  s.host = self;
  s.log = [](void* h, int32_t level, const char* message) {
    self_of(h).log_.push_back(std::to_string(level) + " " + message);
  };
  s.open_port = [](void* h, const char* name, int32_t type, int32_t) {
    return self_of(h).open(name, type);
  };
  s.publish = [](void* h, int32_t port, const void* payload) {
    return self_of(h).publish_to(port, payload);
  };
  s.read = [](void* h, int32_t port, const cubsim_message** out) -> int32_t {
    auto& ports = self_of(h).ports_;
    if (port < 0 || static_cast<size_t>(port) >= ports.size()) return 0;
    const Port& p = ports[static_cast<size_t>(port)];
    if (p.sequence == 0) return 0;
    *out = &p.envelope;
    return 1;
  };
  s.param = [](void* h, const char* name) -> const char* {
    PhysicsHarness& harness = self_of(h);
    harness.read_params_.insert(name);
    const auto it = harness.params_.find(name);
    return it == harness.params_.end() ? nullptr : it->second.c_str();
  };
  s.instance_name = [](void*) { return "physics"; };
  s.sim_time = [](void* h) { return self_of(h).time_; };
  s.random_u64 = [](void* h) -> uint64_t { return self_of(h).random_(); };
  s.random_uniform = [](void* h) {
    return std::uniform_real_distribution<double>(0, 1)(self_of(h).random_);
  };
  s.random_normal = [](void* h) {
    return std::normal_distribution<double>(0, 1)(self_of(h).random_);
  };
  s.scene = [](void* h) { return self_of(h).scene_; };
  s.find_body = [](void* h, const char* name) -> int32_t {
    const cubsim_scene* scene = self_of(h).scene_;
    for (uint32_t i = 0; scene && i < scene->body_count; ++i)
      if (std::strcmp(scene->bodies[i].name, name) == 0) return static_cast<int32_t>(i);
    return -1;
  };
  s.body_pose = [](void* h, int32_t body, double pose[CUBSIM_POSE_SIZE]) {
    PhysicsHarness& harness = self_of(h);
    return harness.descriptor_->physics->body_pose(harness.instance_, body, pose);
  };
  s.body_velocity = [](void* h, int32_t body, double linear[3], double angular[3]) {
    PhysicsHarness& harness = self_of(h);
    return harness.descriptor_->physics->body_velocity(harness.instance_, body, linear, angular);
  };
  s.find_joint = [](void* h, const char* name) -> int32_t {
    const cubsim_scene* scene = self_of(h).scene_;
    for (uint32_t i = 0; scene && i < scene->joint_count; ++i)
      if (std::strcmp(scene->joints[i].name, name) == 0) return static_cast<int32_t>(i);
    return -1;
  };
  s.joint_state = [](void* h, int32_t joint, double* q, double* v, double* e) {
    PhysicsHarness& harness = self_of(h);
    return harness.descriptor_->physics->joint_state(harness.instance_, joint, q, v, e);
  };
  s.report = [](void* h, const char* key, const char* value) -> int32_t {
    self_of(h).reports_[key] = value;
    return CUBSIM_OK;
  };
  s.output_dir = [](void*) {
    static const std::string dir = std::filesystem::temp_directory_path().string();
    return dir.c_str();
  };
  s.request_stop = [](void* h, int32_t, const char* reason) {
    self_of(h).log_.push_back(std::string("stop requested: ") + reason);
  };
  return s;
}

}  // namespace cubsim::test
