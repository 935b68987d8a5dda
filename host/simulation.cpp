#include "simulation.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "cpu_clock.hpp"

namespace cubsim::host {

namespace fs = std::filesystem;

void apply_run_options(WorldSpec& world, const RunOptions& options) {
  for (const std::string& assignment : options.overrides) apply_override(world, assignment);
  if (options.seed) world.seed = *options.seed;
}

Simulation::Simulation(const WorldSpec& world, const RunOptions& options)
    : world_(world), options_(options) {
  apply_run_options(world_, options_);
  context_.seed = world_.seed;
  context_.output_dir =
      options_.output_dir.empty() ? fs::path("cubsim_output") / world_.name : options_.output_dir;
  scene_ = std::make_unique<Scene>(world_);
  context_.scene = scene_.get();

  if (options_.steps)
    budget_ = *options_.steps;
  else
    budget_ = static_cast<uint64_t>(std::llround(
        options_.duration.value_or(world_.duration > 0 ? world_.duration : kDefaultDuration) /
        world_.step));

  load_plugins(options_);
  for (auto& instance : instances_) instance->configure();
  context_.physics->build_physics(scene_->c());
  if (options_.check_only) return;
  for (auto& instance : instances_) instance->start();
}

Simulation::~Simulation() {
  try {
    finish();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

void Simulation::load_plugins(const RunOptions& options) {
  std::vector<fs::path> folders{world_.file.parent_path()};
  for (const auto& p : options.plugin_path) folders.push_back(p);
  const PluginFinder finder(folders);

  auto library_for = [&](const PluginSpec& spec) {
    return spec.library.empty() ? finder.find(spec.plugin) : PluginFinder::load_file(spec.library);
  };

  PluginLibrary physics = library_for(world_.physics);
  if (physics.descriptor->kind != CUBSIM_KIND_PHYSICS)
    throw LoadError(world_.physics.where, "plugin '" + world_.physics.plugin + "' is a " +
                                              kind_name(physics.descriptor->kind) +
                                              " plugin, not a physics backend");
  instances_.push_back(
      std::make_unique<PluginInstance>(world_.physics, std::move(physics), context_));
  context_.physics = instances_.back().get();
  schedule(*instances_.back());

  for (const PluginSpec& spec : world_.plugins) {
    PluginLibrary library = library_for(spec);
    if (library.descriptor->kind == CUBSIM_KIND_PHYSICS)
      throw LoadError(spec.where, "plugin '" + spec.plugin +
                                      "' is a physics backend: name it in <physics plugin=...>");
    instances_.push_back(std::make_unique<PluginInstance>(spec, std::move(library), context_));
    schedule(*instances_.back());
  }
}

void Simulation::schedule(PluginInstance& instance) const {
  const PluginSpec& spec = instance.spec();
  if (instance.is_physics() || spec.rate_hz <= 0) {
    instance.period_ticks = 1;
    return;
  }
  const double ticks = 1.0 / (spec.rate_hz * world_.step);
  instance.period_ticks = std::max(1, static_cast<int>(std::lround(ticks)));
  const double actual = 1.0 / (instance.period_ticks * world_.step);
  if (std::abs(actual - spec.rate_hz) > 1e-6 * spec.rate_hz)
    spdlog::warn("{}: plugin '{}' asks for {} Hz; with a {} s physics step it runs at {} Hz",
                 spec.where.str(), spec.instance, spec.rate_hz, world_.step, actual);
}

bool Simulation::tick() {
  if (finished_ || ticks_ >= budget_ || context_.stop_requested) return false;
  if (tick_boundary_hook_) tick_boundary_hook_(*this);
  context_.sim_time = static_cast<double>(ticks_) * world_.step;
  for (size_t i = 1; i < instances_.size(); ++i) {
    PluginInstance& instance = *instances_[i];
    if (ticks_ % static_cast<uint64_t>(instance.period_ticks) == 0)
      instance.step(context_.sim_time, instance.period_ticks * world_.step);
  }
  instances_.front()->step(context_.sim_time, world_.step);
  ++ticks_;
  context_.sim_time = static_cast<double>(ticks_) * world_.step;
  return ticks_ < budget_ && !context_.stop_requested;
}

bool Simulation::run() {
  const auto begin = std::chrono::steady_clock::now();
  const double cpu_begin = process_cpu_seconds();
  const auto measure = [&] {
    wall_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    cpu_seconds_ = process_cpu_seconds() - cpu_begin;
  };
  try {
    while (tick()) {
      if (options_.realtime)
        std::this_thread::sleep_until(begin + std::chrono::duration<double>(context_.sim_time));
    }
    measure();
    finish();
  } catch (const std::exception& e) {
    measure();
    error_ = e.what();
    try {
      finish();
    } catch (const std::exception& stop_error) {
      spdlog::error("{}", stop_error.what());
    }
    return false;
  }
  if (context_.stop_requested && context_.stop_failed) {
    error_ = context_.stop_reason;
    return false;
  }
  return true;
}

void Simulation::finish() {
  if (finished_) return;
  finished_ = true;
  // Stop in reverse order so that consumers stop before the producers they read.
  std::string first_error;
  for (auto it = instances_.rbegin(); it != instances_.rend(); ++it) {
    try {
      (*it)->stop();
    } catch (const std::exception& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  if (!first_error.empty()) throw PluginError(first_error);
}

nlohmann::json Simulation::report() const {
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& instance : instances_) {
    const PluginLibrary& library = instance->library();
    plugins.push_back({{"name", library.name()},
                       {"instance", instance->spec().instance},
                       {"version", library.version()},
                       {"kind", kind_name(library.descriptor->kind)},
                       {"abi", library.abi()},
                       {"file", library.file.string()},
                       {"rate_hz", 1.0 / (instance->period_ticks * world_.step)},
                       {"steps", instance->step_count()},
                       {"step_time_s", instance->step_seconds()},
                       {"step_cpu_s", instance->step_cpu_seconds()}});
  }
  const double sim_time = static_cast<double>(ticks_) * world_.step;
  nlohmann::json out = {
      {"world", world_.name},
      {"world_file", world_.file.string()},
      {"seed", world_.seed},
      {"physics_step_s", world_.step},
      {"steps", ticks_},
      {"sim_time_s", sim_time},
      {"wall_time_s", wall_seconds_},
      {"real_time_factor", wall_seconds_ > 0 ? sim_time / wall_seconds_ : 0.0},
      {"cpu_time_s", cpu_seconds_},
      {"real_time_factor_cpu", cpu_seconds_ > 0 ? sim_time / cpu_seconds_ : 0.0},
      {"status",
       error_.empty() && !(context_.stop_requested && context_.stop_failed) ? "ok" : "failed"},
      {"plugins", plugins},
      {"metrics", context_.metrics}};
  if (!error_.empty()) out["error"] = error_;
  if (context_.stop_requested) out["stop_reason"] = context_.stop_reason;
  if (!swaps_.empty() || !swap_refusals_.empty()) {
    out["swaps"] = nlohmann::json::array();
    for (const SwapRecord& swap : swaps_) out["swaps"].push_back(to_json(swap));
    out["swap_refusals"] = nlohmann::json::array();
    for (const SwapRefusal& refusal : swap_refusals_)
      out["swap_refusals"].push_back(to_json(refusal));
    out["resident"] = to_json(resident_memory());
  }
  return out;
}

}  // namespace cubsim::host
