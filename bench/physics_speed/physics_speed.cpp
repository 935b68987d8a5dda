// Physics speed: one world run with a baseline and with candidate parameter overrides (e.g.
// physics.freeze=...), interleaved in one process so that both see the same machine load.
//
//   bench_physics_speed WORLD [--duration S] [--repeats R] [--set INSTANCE.PARAM=VALUE]...
//                       [--with INSTANCE.PARAM=VALUE]... [--exclude TEXT]... [--report FILE]
//
// --set applies to both runs, --with to the candidate only. Prints the median CPU time of each
// (the process's CPU clock: on a shared, loaded machine wall time mostly measures the wait),
// their ratio (baseline / candidate: the speed-up), and how far the candidate's result is from
// the baseline's: the largest difference of any body's position (m) and of any joint of
// /<robot>/state (degrees) at the end of the run, leaving out names containing an --exclude text
// (e.g. the frozen links, to see what freezing them does to the rest).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "json_file.hpp"
#include "simulation.hpp"
#include "world_spec.hpp"

using namespace cubsim;

namespace {

struct Outcome {
  double cpu_s = 0;
  std::map<std::string, std::array<double, 3>> body_positions;
  std::map<std::string, double> joint_positions;  // rad, every /<robot>/state of the run
};

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void read_final_state(host::Simulation& sim, Outcome& out) {
  for (const auto& port : sim.context().bus.ports()) {
    if (!port->has_message) continue;
    if (port->type == CUBSIM_MSG_POSES && port->name == "/physics/poses") {
      const auto* p = static_cast<const cubsim_poses*>(port->latest.payload());
      for (uint32_t i = 0; i < p->count; ++i)
        out.body_positions[p->names[i]] = {p->poses[7 * i], p->poses[7 * i + 1],
                                           p->poses[7 * i + 2]};
    }
    if (port->type == CUBSIM_MSG_JOINT_STATE) {
      const auto* s = static_cast<const cubsim_joint_state*>(port->latest.payload());
      for (uint32_t i = 0; i < s->count; ++i)
        out.joint_positions[port->name + ":" + s->names[i]] = s->position[i];
    }
  }
}

Outcome run_once(const std::string& world_file, double duration,
                 const std::vector<std::string>& overrides) {
  host::WorldSpec world = host::load_world(world_file);
  host::RunOptions options;
  options.duration = duration;
  options.overrides = overrides;
  options.output_dir = std::filesystem::temp_directory_path() / "bench_physics_speed";
  host::apply_run_options(world, options);
  host::Simulation sim(world, options);
  const double begin = cpu_seconds();
  while (sim.tick()) {
  }
  Outcome out;
  out.cpu_s = cpu_seconds() - begin;
  if (!sim.error().empty()) throw std::runtime_error("the run failed: " + sim.error());
  read_final_state(sim, out);
  return out;
}

// Largest difference over the entries both outcomes have.
bool excluded(const std::string& name, const std::vector<std::string>& texts) {
  for (const std::string& t : texts)
    if (name.find(t) != std::string::npos) return true;
  return false;
}

std::pair<double, std::string> largest_body_difference(const Outcome& a, const Outcome& b,
                                                       const std::vector<std::string>& exclude) {
  std::pair<double, std::string> worst{0.0, ""};
  for (const auto& [name, p] : a.body_positions) {
    if (excluded(name, exclude)) continue;
    const auto other = b.body_positions.find(name);
    if (other == b.body_positions.end()) continue;
    const double d =
        std::hypot(p[0] - other->second[0], p[1] - other->second[1], p[2] - other->second[2]);
    if (d > worst.first) worst = {d, name};
  }
  return worst;
}

std::pair<double, std::string> largest_joint_difference(const Outcome& a, const Outcome& b,
                                                        const std::vector<std::string>& exclude) {
  std::pair<double, std::string> worst{0.0, ""};
  for (const auto& [name, q] : a.joint_positions) {
    if (excluded(name, exclude)) continue;
    const auto other = b.joint_positions.find(name);
    if (other == b.joint_positions.end()) continue;
    const double d = std::abs(q - other->second) * 180 / M_PI;
    if (d > worst.first) worst = {d, name};
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_file = std::string(CUBSIM_SOURCE_DIR) + "/worlds/icub_home.world.xml";
  double duration = 5;
  int repeats = 3;
  std::vector<std::string> common, candidate, exclude;
  std::string report;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--duration" && i + 1 < argc)
      duration = std::atof(argv[++i]);
    else if (arg == "--repeats" && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--set" && i + 1 < argc)
      common.push_back(argv[++i]);
    else if (arg == "--with" && i + 1 < argc)
      candidate.push_back(argv[++i]);
    else if (arg == "--report" && i + 1 < argc)
      report = argv[++i];
    else if (arg == "--exclude" && i + 1 < argc)
      exclude.push_back(argv[++i]);
    else
      world_file = arg;
  }
  if (candidate.empty()) {
    std::cerr << "bench_physics_speed: give the candidate's overrides with --with "
                 "INSTANCE.PARAM=VALUE (e.g. --with 'physics.freeze=icub/world_fixed')\n";
    return 2;
  }
  spdlog::set_level(spdlog::level::warn);
  try {
    std::vector<std::string> with = common;
    with.insert(with.end(), candidate.begin(), candidate.end());
    std::vector<double> base_s, with_s;
    Outcome base, cand;
    for (int r = 0; r < repeats; ++r) {
      base = run_once(world_file, duration, common);
      cand = run_once(world_file, duration, with);
      base_s.push_back(base.cpu_s);
      with_s.push_back(cand.cpu_s);
    }
    const double speedup = median(base_s) / median(with_s);
    const auto [body_m, body] = largest_body_difference(base, cand, exclude);
    const auto [joint_deg, joint] = largest_joint_difference(base, cand, exclude);
    std::cout << world_file << ", " << duration << " s simulated, " << repeats << " repeats\n"
              << "baseline:  " << median(base_s) << " s of CPU (real-time factor "
              << duration / median(base_s) << ")\n"
              << "candidate: " << median(with_s) << " s of CPU (real-time factor "
              << duration / median(with_s) << ")\n"
              << "speed-up baseline / candidate: " << speedup << '\n'
              << "largest body position difference: " << body_m * 1000 << " mm (" << body << ")\n"
              << "largest joint difference: " << joint_deg << " deg (" << joint << ")\n";
    if (!report.empty())
      host::write_json_atomically(report, {{"world", world_file},
                                           {"duration_s", duration},
                                           {"repeats", repeats},
                                           {"baseline_s", median(base_s)},
                                           {"candidate_s", median(with_s)},
                                           {"speedup", speedup},
                                           {"body_difference_m", body_m},
                                           {"body", body},
                                           {"joint_difference_deg", joint_deg},
                                           {"joint", joint}});
  } catch (const std::exception& e) {
    std::cerr << "bench_physics_speed: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
