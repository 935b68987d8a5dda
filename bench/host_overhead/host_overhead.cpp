// Host overhead: the same world stepped by a bare ODE program and by the cubsim host with the
// physics_ode plugin, interleaved in one run so that both see the same machine load.
//
//   bench_host_overhead [WORLD] [--steps N] [--repeats R] [--report FILE]
//
// Prints the median time per step of each and their ratio (cubsim / bare ODE).
#include "bare_ode.hpp"
#include "json_file.hpp"
#include "simulation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace cubsim;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

double time_bare(const host::WorldSpec& world, uint64_t steps) {
  host::Scene scene(world);
  bench::BareOde bare(scene.c(), {});
  const auto begin = std::chrono::steady_clock::now();
  for (uint64_t i = 0; i < steps; ++i) bare.step(world.step);
  return seconds_since(begin);
}

double time_cubsim(const host::WorldSpec& world, uint64_t steps) {
  host::RunOptions options;
  options.steps = steps;
  host::Simulation simulation(world, options);
  const auto begin = std::chrono::steady_clock::now();
  while (simulation.tick()) {
  }
  return seconds_since(begin);
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_file = std::string(CUBSIM_SOURCE_DIR) + "/worlds/falling_objects.world.xml";
  uint64_t steps = 5000;
  int repeats = 5;
  std::string report;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--steps" && i + 1 < argc) steps = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--repeats" && i + 1 < argc) repeats = std::atoi(argv[++i]);
    else if (arg == "--report" && i + 1 < argc) report = argv[++i];
    else world_file = arg;
  }
  spdlog::set_level(spdlog::level::warn);
  try {
    const host::WorldSpec world = host::load_world(world_file);
    std::vector<double> bare, hosted;
    for (int r = 0; r < repeats; ++r) {
      bare.push_back(time_bare(world, steps));
      hosted.push_back(time_cubsim(world, steps));
    }
    const double ratio = median(hosted) / median(bare);
    std::cout << "world " << world.name << ", " << steps << " steps, " << repeats << " repeats\n"
              << "bare ODE:  " << 1e6 * median(bare) / steps << " us/step\n"
              << "cubsim:    " << 1e6 * median(hosted) / steps << " us/step\n"
              << "ratio cubsim / bare ODE: " << ratio << '\n';
    if (!report.empty())
      host::write_json_atomically(report, {{"world", world.name},
                                           {"steps", steps},
                                           {"repeats", repeats},
                                           {"bare_ode_us_per_step", 1e6 * median(bare) / steps},
                                           {"cubsim_us_per_step", 1e6 * median(hosted) / steps},
                                           {"ratio", ratio}});
  } catch (const std::exception& e) {
    std::cerr << "bench_host_overhead: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
