#include <spdlog/spdlog.h>

#include <iostream>

#include "commands.hpp"
#include "image_recorder.hpp"
#include "json_file.hpp"
#include "run_progress.hpp"
#include "swap_triggers.hpp"

namespace cubsim::host {

std::string version_line() {
  return std::string("cubsim ") + CUBSIM_VERSION + " (plugin ABI " + host_abi() + ")";
}

int run_world(const RunCommand& command) {
  std::unique_ptr<Simulation> simulation;
  try {
    const WorldSpec world = load_world(command.world);
    simulation = std::make_unique<Simulation>(world, command.options);
  } catch (const std::exception& e) {
    std::cerr << "cubsim: " << e.what() << '\n';
    return 1;
  }
  std::unique_ptr<ImageRecorder> recorder;
  if (!command.record_dir.empty()) {
    try {
      recorder = std::make_unique<ImageRecorder>(command.record_dir, command.record_video);
      simulation->context().bus.images_recorded = true;  // cameras nobody reads render for it
    } catch (const std::exception& e) {
      std::cerr << "cubsim: " << e.what() << '\n';
      return 1;
    }
  }
  SwapTriggers triggers(*simulation, command.scheduled_swaps, command.watch);
  bool ok = true;
  {
    RunProgress progress(simulation->step(), simulation->step_budget());
    // Before each tick: record what the last tick published, show progress, then swap triggers.
    simulation->set_tick_boundary_hook([&](Simulation& s) {
      if (recorder) recorder->record(s.context().bus);
      progress.update(s.steps_done());
      triggers.poll(s);
    });
    ok = simulation->run();
  }
  if (recorder) {
    try {
      recorder->record(simulation->context().bus);  // the last tick's images
      recorder->finish();
    } catch (const std::exception& e) {
      std::cerr << "cubsim: " << e.what() << '\n';
      ok = false;
    }
  }
  const nlohmann::json report = simulation->report();
  if (!command.report.empty()) {
    try {
      write_json_atomically(command.report, report);
    } catch (const std::exception& e) {
      std::cerr << "cubsim: " << e.what() << '\n';
      return 1;
    }
  }
  if (!ok) {
    std::cerr << "cubsim: run failed at t = " << report["sim_time_s"].get<double>()
              << " s: " << simulation->error() << '\n';
    return 1;
  }
  spdlog::info(
      "{}: {} steps, {:.3f} s simulated in {:.3f} s (real-time factor {:.1f}; {:.3f} s of CPU, "
      "{:.1f} on one core)",
      report["world"].get<std::string>(), report["steps"].get<uint64_t>(),
      report["sim_time_s"].get<double>(), report["wall_time_s"].get<double>(),
      report["real_time_factor"].get<double>(), report["cpu_time_s"].get<double>(),
      report["real_time_factor_cpu"].get<double>());
  return 0;
}

}  // namespace cubsim::host
