// The cubsim subcommands. Each returns the process exit code: 0 success, 1 failure.
#pragma once

#include "batch_runner.hpp"
#include "simulation.hpp"
#include "swap_triggers.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cubsim::host {

struct RunCommand {
  std::filesystem::path world;
  RunOptions options;
  std::filesystem::path report;  // empty: none
  bool watch = false;            // hot-swap plugins whose library file changes
  std::vector<ScheduledSwap> scheduled_swaps;
  std::filesystem::path record_dir;  // empty: record nothing
  bool record_video = false;         // also an MP4 per image port
};
int run_world(const RunCommand& command);

struct BatchCommand {
  BatchOptions options;  // seed, jobs, shard and a default out are filled in from these:
  std::optional<uint64_t> seed;
  std::optional<unsigned> jobs;
  std::string shard;  // "I/K"; empty: from SLURM_ARRAY_TASK_ID, or the whole batch
};
int batch_command(const BatchCommand& command);

struct BatchMergeCommand {
  std::filesystem::path out;
  std::vector<std::filesystem::path> inputs;
};
int batch_merge_command(const BatchMergeCommand& command);

struct CheckCommand {
  std::filesystem::path world;
  std::vector<std::string> overrides;
  std::vector<std::filesystem::path> plugin_path;
};
int check_world(const CheckCommand& command);

int list_plugins(const std::vector<std::filesystem::path>& plugin_path, bool json);

int describe_robot_command(const std::filesystem::path& urdf, bool json);

std::string version_line();  // "cubsim 0.1.0 (plugin ABI 1.1)"

}  // namespace cubsim::host
