// Batch runs: N episodes of one world, each in its own `cubsim run` process (so a crash or a
// hang costs one episode), J at a time, episode k with seed S + k. Each finished episode appends
// one line to the results file; a per-episode time limit kills hung runs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cubsim::host {

// The index-th of count slices of the episodes: those with episode % count == index.
struct Shard {
  uint64_t index = 0;
  uint64_t count = 1;
};
// "I/K"; throws std::invalid_argument with what is wrong.
Shard parse_shard(const std::string& text);
// From a Slurm job array (SLURM_ARRAY_TASK_ID, _MIN, _COUNT); nullopt outside one.
std::optional<Shard> shard_from_slurm();

struct BatchOptions {
  std::filesystem::path world;
  uint64_t episodes = 1;
  unsigned jobs = 1;
  uint64_t base_seed = 0;
  std::filesystem::path out;
  std::vector<std::string> overrides;
  std::vector<std::filesystem::path> plugin_path;
  std::optional<uint64_t> steps;
  std::optional<double> duration;
  double time_limit_s = 600;
  bool resume = false;
  bool keep_episode_files = false;  // keep each episode's log, report and plugin outputs
  Shard shard;
};

// The episodes of this shard, without those already finished.
std::vector<uint64_t> episodes_to_run(const BatchOptions& options,
                                      const std::vector<nlohmann::json>& finished);

// Runs the episodes, appending to options.out; returns the results of this invocation.
std::vector<nlohmann::json> run_batch(const BatchOptions& options,
                                      const std::vector<uint64_t>& episodes);

}  // namespace cubsim::host
