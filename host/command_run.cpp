#include "commands.hpp"
#include "json_file.hpp"
#include "swap_triggers.hpp"

#include <spdlog/spdlog.h>

#include <iostream>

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
  SwapTriggers triggers(*simulation, command.scheduled_swaps, command.watch);
  simulation->set_tick_boundary_hook([&triggers](Simulation& s) { triggers.poll(s); });
  const bool ok = simulation->run();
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
  spdlog::info("{}: {} steps, {:.3f} s simulated in {:.3f} s (real-time factor {:.1f})",
               report["world"].get<std::string>(), report["steps"].get<uint64_t>(),
               report["sim_time_s"].get<double>(), report["wall_time_s"].get<double>(),
               report["real_time_factor"].get<double>());
  return 0;
}

}  // namespace cubsim::host
