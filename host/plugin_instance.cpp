#include "plugin_instance.hpp"

#include <chrono>
#include <filesystem>
#include <sstream>

#include "cpu_clock.hpp"

namespace cubsim::host {

PluginInstance::PluginInstance(PluginSpec spec, PluginLibrary library, RunContext& context)
    : spec_(std::move(spec)),
      library_(std::move(library)),
      context_(context),
      random_(context.seed, spec_.instance) {
  services_ = make_host_services(*this);
}

PluginInstance::~PluginInstance() {
  if (self_ != nullptr) descriptor().destroy(self_);
}

void PluginInstance::check(int32_t status, const char* callback) {
  if (status == CUBSIM_OK) return;
  const char* message = descriptor().last_error(self_);
  throw PluginError("plugin '" + spec_.instance + "' (" + library_.name() + " " +
                    library_.version() + ") failed in " + callback + ": " +
                    (message && *message ? message : "no reason given"));
}

void PluginInstance::configure() {
  self_ = descriptor().create(&services_);
  if (self_ == nullptr) {
    const char* message = descriptor().last_error(nullptr);
    throw PluginError("plugin '" + spec_.instance + "' could not be created: " +
                      (message && *message ? message : "no reason given"));
  }
  check(descriptor().configure(self_), "configure");
  check_unread_params();
}

void PluginInstance::check_unread_params() const {
  for (const auto& [name, value] : spec_.params) {
    if (read_params_.count(name)) continue;
    std::ostringstream known;
    for (const auto& r : read_params_) known << (known.tellp() > 0 ? ", " : "") << r;
    throw LoadError(value.where, "plugin '" + spec_.instance + "' (" + library_.name() +
                                     ") has no parameter '" + name + "'" +
                                     (read_params_.empty() ? std::string(" (it takes none)")
                                                           : "; it reads: " + known.str()));
  }
}

void PluginInstance::build_physics(const cubsim_scene& scene) {
  check(descriptor().physics->build(self_, &scene), "build");
}

void PluginInstance::start() {
  check(descriptor().start(self_), "start");
  started_ = true;
}

void PluginInstance::step(double sim_time, double dt) {
  const auto begin = std::chrono::steady_clock::now();
  const double cpu_begin = thread_cpu_seconds();
  const int32_t status = descriptor().step(self_, sim_time, dt);
  step_cpu_seconds_ += thread_cpu_seconds() - cpu_begin;
  step_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ++step_count_;
  check(status, "step");
}

void PluginInstance::stop() {
  if (!started_) return;
  started_ = false;
  check(descriptor().stop(self_), "stop");
}

namespace {
int32_t append_bytes(void* sink, const void* data, uint64_t size) {
  auto* out = static_cast<std::vector<uint8_t>*>(sink);
  const auto* bytes = static_cast<const uint8_t*>(data);
  if (size > 0 && bytes == nullptr) return CUBSIM_ERROR;
  out->insert(out->end(), bytes, bytes + size);
  return CUBSIM_OK;
}
}  // namespace

std::vector<uint8_t> PluginInstance::save_state() {
  std::vector<uint8_t> state;
  check(descriptor().save_state(self_, &state, &append_bytes), "save_state");
  return state;
}

void PluginInstance::load_state(const std::vector<uint8_t>& state) {
  check(descriptor().load_state(self_, state.data(), state.size()), "load_state");
}

void PluginInstance::continue_from(const PluginInstance& retired) {
  random_ = retired.random_;
  step_count_ = retired.step_count_;
  step_seconds_ = retired.step_seconds_;
  step_cpu_seconds_ = retired.step_cpu_seconds_;
  period_ticks = retired.period_ticks;
}

const char* PluginInstance::param(const char* name) {
  if (name == nullptr) return nullptr;
  read_params_.insert(name);
  auto it = spec_.params.find(name);
  return it == spec_.params.end() ? nullptr : it->second.value.c_str();
}

const std::string& PluginInstance::output_dir() {
  if (output_dir_.empty()) {
    std::filesystem::create_directories(context_.output_dir);
    output_dir_ = context_.output_dir.string();
  }
  return output_dir_;
}

}  // namespace cubsim::host
