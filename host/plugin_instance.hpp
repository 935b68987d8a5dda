// One plugin instance: its library, the C object it created, its host-services table, its
// parameters (and which of them it read), its random stream and its timing.
#pragma once

#include <cubsim/cubsim.h>

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "plugin_library.hpp"
#include "random_stream.hpp"
#include "run_context.hpp"
#include "world_spec.hpp"

namespace cubsim::host {

// A plugin callback returned an error: the message names the instance and the callback.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PluginInstance {
 public:
  PluginInstance(PluginSpec spec, PluginLibrary library, RunContext& context);
  ~PluginInstance();
  PluginInstance(const PluginInstance&) = delete;
  PluginInstance& operator=(const PluginInstance&) = delete;

  // Calls create and configure; throws PluginError, or LoadError naming the file:line of a
  // parameter the plugin never read.
  void configure();
  void build_physics(const cubsim_scene& scene);
  void start();
  void step(double sim_time, double dt);
  void stop();
  std::vector<uint8_t> save_state();
  void load_state(const std::vector<uint8_t>& state);
  // Hot swap: continue `retired`'s random stream, step count and step timing.
  void continue_from(const PluginInstance& retired);

  const PluginSpec& spec() const { return spec_; }
  const PluginLibrary& library() const { return library_; }
  const cubsim_plugin_descriptor& descriptor() const { return *library_.descriptor; }
  void* self() const { return self_; }
  bool is_physics() const { return descriptor().kind == CUBSIM_KIND_PHYSICS; }

  uint64_t step_count() const { return step_count_; }
  double step_seconds() const { return step_seconds_; }
  // CPU time of this plugin's steps (its thread's clock): what it costs, whatever the load.
  double step_cpu_seconds() const { return step_cpu_seconds_; }
  int period_ticks = 1;  // steps every period_ticks physics steps

  // Host services, reached through the C table.
  const char* param(const char* name);
  RandomStream& random() { return random_; }
  RunContext& context() { return context_; }
  const std::string& output_dir();

 private:
  void check(int32_t status, const char* callback);
  void check_unread_params() const;

  PluginSpec spec_;
  PluginLibrary library_;
  RunContext& context_;
  RandomStream random_;
  cubsim_host_services services_{};
  void* self_ = nullptr;
  std::set<std::string> read_params_;
  std::string output_dir_;
  uint64_t step_count_ = 0;
  double step_seconds_ = 0;
  double step_cpu_seconds_ = 0;
  bool started_ = false;
};

// The services table for one instance (host_services.cpp).
cubsim_host_services make_host_services(PluginInstance& instance);

}  // namespace cubsim::host
