// `cubsim batch` and `cubsim batch-merge`.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include "batch_results.hpp"
#include "batch_summary.hpp"
#include "commands.hpp"

namespace cubsim::host {

namespace fs = std::filesystem;

namespace {

Shard chosen_shard(const BatchCommand& command) {
  if (!command.shard.empty()) return parse_shard(command.shard);
  return shard_from_slurm().value_or(Shard{});
}

fs::path default_out(const Shard& shard) {
  if (shard.count == 1) return "results.jsonl";
  return "results.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) +
         ".jsonl";
}

BatchOptions batch_options(const BatchCommand& command) {
  BatchOptions options = command.options;
  WorldSpec world = load_world(options.world);  // refuse a broken world before any episode
  options.base_seed = command.seed.value_or(world.seed);
  options.jobs = command.jobs.value_or(std::max(1u, std::thread::hardware_concurrency()));
  options.shard = chosen_shard(command);
  if (options.out.empty()) options.out = default_out(options.shard);
  return options;
}

}  // namespace

int batch_command(const BatchCommand& command) {
  BatchOptions options;
  std::vector<nlohmann::json> finished;
  try {
    options = batch_options(command);
    finished = read_results(options.out);
    if (!finished.empty() && !options.resume) {
      std::cerr << "cubsim: " << options.out.string() << " already holds " << finished.size()
                << " results; pass --resume to finish the batch, or choose another --out\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "cubsim: " << e.what() << '\n';
    return 1;
  }
  const std::vector<uint64_t> episodes = episodes_to_run(options, finished);
  spdlog::info(
      "batch of {}: shard {}/{}, {} episodes to run ({} already done), {} at a time, "
      "results in {}",
      options.world.string(), options.shard.index, options.shard.count, episodes.size(),
      finished.size(), options.jobs, options.out.string());
  try {
    run_batch(options, episodes);
  } catch (const std::exception& e) {
    std::cerr << "cubsim: " << e.what() << '\n';
    return 1;
  }
  print_summary(std::cout, summarise(read_results(options.out)));
  return 0;
}

int batch_merge_command(const BatchMergeCommand& command) {
  std::vector<nlohmann::json> merged;
  std::map<uint64_t, std::string> source;
  try {
    for (const fs::path& input : command.inputs) {
      if (!fs::exists(input)) throw std::runtime_error(input.string() + " does not exist");
      for (nlohmann::json& result : read_results(input)) {
        const uint64_t episode = result["episode"].get<uint64_t>();
        if (auto seen = source.find(episode); seen != source.end()) {
          spdlog::warn("episode {} is in both {} and {}; keeping the first", episode, seen->second,
                       input.string());
          continue;
        }
        source[episode] = input.string();
        merged.push_back(std::move(result));
      }
    }
    std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) {
      return a["episode"].template get<uint64_t>() < b["episode"].template get<uint64_t>();
    });
    write_results_atomically(command.out, merged);
  } catch (const std::exception& e) {
    std::cerr << "cubsim: " << e.what() << '\n';
    return 1;
  }
  spdlog::info("merged {} results from {} files into {}", merged.size(), command.inputs.size(),
               command.out.string());
  print_summary(std::cout, summarise(merged));
  return 0;
}

}  // namespace cubsim::host
