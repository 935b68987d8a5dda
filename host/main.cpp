// cubsim: the command line. Each subcommand lives in its own command_*.cpp.
#include <malloc.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <tuple>

#include "commands.hpp"

namespace {

using cubsim::host::RunCommand;
using SwapAt = std::vector<std::tuple<double, std::string, std::string>>;

// Images and their working copies are allocated and freed every frame. Above glibc's mmap
// threshold each one is a fresh mapping whose pages fault in again, which cost vision half its
// CPU in the enactive world; kept in the heap, freed buffers are simply reused.
void reuse_large_buffers() {
  constexpr int kMmapThreshold = 64 << 20;   // bytes: larger allocations still get a mapping
  constexpr int kTrimThreshold = 256 << 20;  // bytes of free heap kept before returning any
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
}

void setup_logging(bool quiet, bool verbose) {
  auto logger = spdlog::stderr_color_mt("cubsim");
  logger->set_pattern("[%^%l%$] %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(verbose ? spdlog::level::debug
                    : quiet ? spdlog::level::warn
                            : spdlog::level::info);
}

void add_run(CLI::App& app, RunCommand& run, uint64_t& steps, double& duration, uint64_t& seed,
             SwapAt& swap_at) {
  CLI::App* cmd = app.add_subcommand("run", "Run a world headless, as fast as the machine allows");
  cmd->add_option("world", run.world, "World file (.world.xml)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* steps_opt = cmd->add_option("--steps", steps, "Number of physics steps to run");
  cmd->add_option("--duration", duration, "Seconds of simulated time to run (default 10)")
      ->excludes(steps_opt)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", seed, "World seed (overrides the world file's)");
  cmd->add_option("--report", run.report, "Write a JSON report of the run to this file");
  cmd->add_option("--set", run.options.overrides, "Override a parameter: INSTANCE.PARAM=VALUE")
      ->type_name("INSTANCE.PARAM=VALUE");
  cmd->add_option("--plugin-path", run.options.plugin_path, "Extra folder to search for plugins");
  cmd->add_option("--output", run.options.output_dir,
                  "Folder for the plugins' outputs (default cubsim_output/<world name>)");
  cmd->add_flag("--realtime", run.options.realtime, "Pace the simulation to the wall clock");
  auto* record = cmd->add_option("--record", run.record_dir,
                                 "Save every image port as PNG frames, one folder per port");
  cmd->add_flag("--record-video", run.record_video, "With --record, also write an MP4 per port")
      ->needs(record);
  cmd->add_flag("--watch", run.watch, "Hot-swap a plugin when its library file changes");
  // Hidden: scripted swaps for tests and experiments (TIME INSTANCE LIBRARY, repeatable).
  cmd->add_option("--swap-at", swap_at)->group("");
}

struct BatchArguments {
  cubsim::host::BatchCommand command;
  uint64_t seed = 0, steps = 0;
  unsigned jobs = 1;
  double duration = 0;
};

CLI::App* add_batch(CLI::App& app, BatchArguments& batch) {
  cubsim::host::BatchOptions& o = batch.command.options;
  CLI::App* cmd =
      app.add_subcommand("batch", "Run many episodes of a world, one process each, J at a time");
  cmd->add_option("world", o.world, "World file (.world.xml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--episodes", o.episodes, "Number of episodes")->required();
  cmd->add_option("--jobs", batch.jobs, "Episodes at a time (default: the number of cores)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", batch.seed, "Episode k runs with seed S+k (default: the world's)");
  cmd->add_option("--out", o.out, "Results, one JSON line per episode (default results.jsonl)");
  cmd->add_option("--set", o.overrides, "Override a parameter: INSTANCE.PARAM=VALUE");
  cmd->add_option("--plugin-path", o.plugin_path, "Extra folder to search for plugins");
  auto* steps = cmd->add_option("--steps", batch.steps, "Physics steps per episode");
  cmd->add_option("--duration", batch.duration, "Seconds of sim time per episode")->excludes(steps);
  cmd->add_option("--time-limit", o.time_limit_s, "Wall seconds before an episode is killed")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", o.resume, "Skip the episodes already in the results file");
  cmd->add_option("--shard", batch.command.shard,
                  "Run the I-th of K slices (default: from SLURM_ARRAY_TASK_ID)")
      ->type_name("I/K");
  cmd->add_flag("--keep", o.keep_episode_files, "Keep every episode's log, report and outputs");
  return cmd;
}

void finish_batch_arguments(CLI::App& cmd, BatchArguments& batch) {
  if (cmd.count("--seed")) batch.command.seed = batch.seed;
  if (cmd.count("--jobs")) batch.command.jobs = batch.jobs;
  if (cmd.count("--steps")) batch.command.options.steps = batch.steps;
  if (cmd.count("--duration")) batch.command.options.duration = batch.duration;
}

}  // namespace

int main(int argc, char** argv) {
  reuse_large_buffers();
  CLI::App app{"cubsim — simulator and cognitive-architecture host for developmental robotics"};
  app.require_subcommand(0, 1);
  bool show_version = false, quiet = false, verbose = false;
  app.add_flag("--version", show_version, "Print the version and the plugin ABI");
  app.add_flag("-q,--quiet", quiet, "Only print warnings and errors");
  app.add_flag("-v,--verbose", verbose, "Print debug messages");

  RunCommand run;
  uint64_t steps = 0, seed = 0;
  double duration = 0;
  SwapAt swap_at;
  add_run(app, run, steps, duration, seed, swap_at);

  BatchArguments batch;
  CLI::App* batch_cmd = add_batch(app, batch);
  cubsim::host::BatchMergeCommand merge;
  CLI::App* merge_cmd = app.add_subcommand("batch-merge", "Join the results files of batch shards");
  merge_cmd->add_option("--out", merge.out, "Merged results file")->required();
  merge_cmd->add_option("inputs", merge.inputs, "Shard results files")->required();

  cubsim::host::CheckCommand check;
  CLI::App* check_cmd =
      app.add_subcommand("check", "Load a world, its robots and plugins; report every problem");
  check_cmd->add_option("world", check.world, "World file")->required();
  check_cmd->add_option("--set", check.overrides, "Override a parameter: INSTANCE.PARAM=VALUE");
  check_cmd->add_option("--plugin-path", check.plugin_path, "Extra folder to search for plugins");

  std::vector<std::filesystem::path> plugin_path;
  bool plugins_json = false;
  CLI::App* plugins_cmd = app.add_subcommand("plugins", "List the plugins cubsim can find");
  plugins_cmd->add_option("--plugin-path", plugin_path, "Extra folder to search for plugins");
  plugins_cmd->add_flag("--json", plugins_json, "Print JSON");

  std::filesystem::path urdf;
  bool describe_json = false;
  CLI::App* describe_cmd = app.add_subcommand("describe", "Print what a robot (URDF) file holds");
  describe_cmd->add_option("robot", urdf, "Robot file (.urdf)")->required();
  describe_cmd->add_flag("--json", describe_json, "Print JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  setup_logging(quiet, verbose);

  if (show_version) {
    std::cout << cubsim::host::version_line() << '\n';
    return 0;
  }
  if (app.got_subcommand("run")) {
    CLI::App* cmd = app.get_subcommand("run");
    if (cmd->count("--steps")) run.options.steps = steps;
    if (cmd->count("--duration")) run.options.duration = duration;
    if (cmd->count("--seed")) run.options.seed = seed;
    for (const auto& [time, instance, file] : swap_at)
      run.scheduled_swaps.push_back({time, instance, file});
    return cubsim::host::run_world(run);
  }
  if (app.got_subcommand(batch_cmd)) {
    finish_batch_arguments(*batch_cmd, batch);
    return cubsim::host::batch_command(batch.command);
  }
  if (app.got_subcommand(merge_cmd)) return cubsim::host::batch_merge_command(merge);
  if (app.got_subcommand(check_cmd)) return cubsim::host::check_world(check);
  if (app.got_subcommand(plugins_cmd)) return cubsim::host::list_plugins(plugin_path, plugins_json);
  if (app.got_subcommand(describe_cmd))
    return cubsim::host::describe_robot_command(urdf, describe_json);
  std::cout << app.help();
  return 0;
}
