// One run of a world: the loaded plugins, the scene, and the scheduler that steps them.
//
// Each tick: every plugin due at the current sim time steps, in world-file order, then the
// physics plugin advances the scene by one physics step. A plugin of rate r steps every
// round(1 / (r * step)) physics steps.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hot_swap.hpp"
#include "plugin_finder.hpp"
#include "plugin_instance.hpp"
#include "run_context.hpp"
#include "scene.hpp"
#include "world_spec.hpp"

namespace cubsim::host {

struct RunOptions {
  std::optional<uint64_t> steps;
  std::optional<double> duration;  // seconds of sim time
  std::optional<uint64_t> seed;
  bool realtime = false;
  std::vector<std::string> overrides;  // "instance.param=value"
  std::vector<std::filesystem::path> plugin_path;
  std::filesystem::path output_dir;  // empty: cubsim_output/<world name>
  bool check_only = false;           // configure and build, but never start
};

constexpr double kDefaultDuration = 10.0;

class Simulation {
 public:
  // Loads and configures every plugin and builds the scene in the physics backend.
  Simulation(const WorldSpec& world, const RunOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Runs until the step budget is spent or a plugin asks to stop. Returns false when the run
  // failed (a plugin error or a failed stop request); the reason is in error().
  bool run();
  // One tick; false once the run should end.
  bool tick();

  nlohmann::json report() const;
  const std::string& error() const { return error_; }
  uint64_t steps_done() const { return ticks_; }
  uint64_t step_budget() const { return budget_; }
  double step() const { return world_.step; }
  RunContext& context() { return context_; }
  const std::vector<std::unique_ptr<PluginInstance>>& instances() const { return instances_; }

  // Hot swap (hot_swap.cpp): replaces `instance` by one from `file` now, which must be a tick
  // boundary. Returns the refusal, empty on success; on refusal the old instance runs on.
  std::string swap(const std::string& instance, const std::filesystem::path& file);
  const std::vector<SwapRecord>& swaps() const { return swaps_; }
  // Called before every tick: where swap triggers run.
  void set_tick_boundary_hook(std::function<void(Simulation&)> hook) {
    tick_boundary_hook_ = std::move(hook);
  }

 private:
  void load_plugins(const RunOptions& options);
  void schedule(PluginInstance& instance) const;
  void finish();

  WorldSpec world_;
  RunOptions options_;
  std::unique_ptr<Scene> scene_;
  RunContext context_;
  std::vector<std::unique_ptr<PluginInstance>> instances_;  // physics first, then world order
  uint64_t ticks_ = 0;
  uint64_t budget_ = 0;
  double wall_seconds_ = 0;
  double cpu_seconds_ = 0;  // the process's CPU clock over the run (every thread)
  bool finished_ = false;
  std::string error_;
  std::vector<SwapRecord> swaps_;
  std::vector<SwapRefusal> swap_refusals_;
  std::function<void(Simulation&)> tick_boundary_hook_;
};

// Applies --set overrides and the seed option to a loaded world.
void apply_run_options(WorldSpec& world, const RunOptions& options);

}  // namespace cubsim::host
