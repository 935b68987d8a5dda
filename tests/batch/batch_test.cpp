// Batch runs through the real executable, headless (no DISPLAY): one line per episode, resume
// after a kill without repeats, a crashing episode recorded while the batch goes on, a hung one
// killed at its time limit, and two merged shards equal to one unsharded batch.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "random_stream.hpp"
#include "run_cubsim.hpp"

namespace {

using cubsim::testing::run_cubsim;
using cubsim::testing::scratch;
namespace fs = std::filesystem;

const std::string kFalling = std::string(WORLDS_DIR) + "/falling_objects.world.xml";

std::vector<nlohmann::json> lines_of(const fs::path& file) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// Wall-clock timings are the only values that differ between identical runs.
void drop_timings(nlohmann::json& value) {
  if (!value.is_object()) return;
  for (auto it = value.begin(); it != value.end();) {
    const std::string& key = it.key();
    const bool timing = key.size() > 7 && key.ends_with("_time_s") && key != "sim_time_s";
    if (timing) {
      it = value.erase(it);
    } else {
      drop_timings(*it);
      ++it;
    }
  }
}

std::map<uint64_t, nlohmann::json> by_episode(const std::vector<nlohmann::json>& lines) {
  std::map<uint64_t, nlohmann::json> episodes;
  for (nlohmann::json line : lines) {
    drop_timings(line);
    EXPECT_TRUE(episodes.emplace(line["episode"].get<uint64_t>(), line).second)
        << "episode " << line["episode"] << " appears twice";
  }
  return episodes;
}

TEST(Batch, TwentyEpisodesGiveTwentyLinesAndASummary) {
  const fs::path out = scratch("twenty") / "r.jsonl";
  const auto outcome = run_cubsim("batch " + kFalling +
                                  " --episodes 20 --jobs 2 --duration 0.2 --out " + out.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto lines = lines_of(out);
  ASSERT_EQ(lines.size(), 20u);
  const auto episodes = by_episode(lines);
  ASSERT_EQ(episodes.size(), 20u);
  for (const auto& [k, line] : episodes) {
    EXPECT_EQ(line["seed"], 7 + k);  // the world's seed plus the episode number
    EXPECT_EQ(line["status"], "ok") << line.dump();
    EXPECT_EQ(line["metrics"]["physics"]["steps"], 200);
  }
  EXPECT_NE(outcome.output.find("20 episodes:  ok 20"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("physics.mean_contacts_per_step"), std::string::npos);
  EXPECT_EQ(outcome.output.find("running 0"), std::string::npos) << "a bar off a terminal";
  EXPECT_FALSE(fs::exists(out.string() + ".episodes")) << "ok episodes leave nothing behind";
}

TEST(Batch, KilledBatchResumesWithoutRepeats) {
  const fs::path out = scratch("resume") / "r.jsonl";
  const std::string batch =
      "batch " + kFalling + " --episodes 8 --jobs 1 --duration 0.2 --out " + out.string();
  // In a session of its own, so that the kill takes the running episode too (as Ctrl-C would).
  FILE* started = popen(("setsid sh -c 'echo $$; exec " + std::string(CUBSIM_EXE) + " " + batch +
                         " >/dev/null 2>&1' &")
                            .c_str(),
                        "r");
  ASSERT_NE(started, nullptr);
  int session = 0;
  ASSERT_EQ(fscanf(started, "%d", &session), 1);
  pclose(started);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_of(out).size() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(-session, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto before = lines_of(out);
  ASSERT_GE(before.size(), 3u);
  ASSERT_LT(before.size(), 8u) << "the batch finished before it could be killed";
  std::ofstream(out, std::ios::app) << R"({"episode": 7, "seed")";  // torn by the kill

  const auto refused = run_cubsim(batch);
  EXPECT_EQ(refused.exit_code, 1) << "an existing results file needs --resume";
  const auto resumed = run_cubsim(batch + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto after = lines_of(out);
  ASSERT_EQ(after.size(), 8u);
  EXPECT_EQ(by_episode(after).size(), 8u);
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(after[i], before[i]);
}

TEST(Batch, CrashingEpisodeIsRecordedAndTheBatchGoesOn) {
  const fs::path out = scratch("crash") / "r.jsonl";
  // The first draw of episode 2's stream (world seed 100 + 2) arms the crash.
  const uint64_t armed = cubsim::host::RandomStream(102, "crasher").next_u64();
  const auto outcome = run_cubsim(std::string("batch ") + CRASH_WORLD +
                                  " --episodes 5 --jobs 2 --duration 0.5 --set crasher.crash_on=" +
                                  std::to_string(armed) + " --out " + out.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto episodes = by_episode(lines_of(out));
  ASSERT_EQ(episodes.size(), 5u);
  for (const auto& [k, line] : episodes) {
    if (k == 2) {
      EXPECT_EQ(line["status"], "failed");
      EXPECT_EQ(line["signal"], "SIGSEGV");
    } else {
      EXPECT_EQ(line["status"], "ok") << line.dump();
      EXPECT_TRUE(line["metrics"]["crasher"]["draw"].is_number());
    }
  }
  EXPECT_NE(outcome.output.find("episode 2 (seed 102) failed, killed by SIGSEGV"),
            std::string::npos)
      << outcome.output;
  EXPECT_NE(outcome.output.find("5 episodes:  failed 1  ok 4"), std::string::npos)
      << outcome.output;
  EXPECT_TRUE(fs::exists(out.string() + ".episodes/episode-2/log.txt"));
}

TEST(Batch, HungEpisodesAreKilledAtTheTimeLimit) {
  const fs::path out = scratch("hung") / "r.jsonl";
  const auto begin = std::chrono::steady_clock::now();
  const auto outcome =
      run_cubsim(std::string("batch ") + CRASH_WORLD +
                 " --episodes 2 --jobs 2 --duration 100000 --time-limit 1 --out " + out.string());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto lines = lines_of(out);
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& line : lines) {
    EXPECT_EQ(line["status"], "timeout");
    EXPECT_EQ(line["signal"], "SIGKILL");
  }
  EXPECT_LT(seconds, 30);
}

TEST(Batch, TwoMergedShardsEqualOneUnshardedBatch) {
  const fs::path dir = scratch("shards");
  const std::string batch =
      std::string("batch ") + CRASH_WORLD + " --episodes 5 --jobs 2 --duration 0.1 --out ";
  ASSERT_EQ(run_cubsim(batch + (dir / "all.jsonl").string()).exit_code, 0);
  ASSERT_EQ(run_cubsim(batch + (dir / "a.jsonl").string() + " --shard 0/2").exit_code, 0);
  // The second shard takes its index from a Slurm job array, as on a cluster.
  setenv("SLURM_ARRAY_TASK_ID", "1", 1);
  setenv("SLURM_ARRAY_TASK_COUNT", "2", 1);
  const auto slurm = run_cubsim(batch + (dir / "b.jsonl").string());
  unsetenv("SLURM_ARRAY_TASK_ID");
  unsetenv("SLURM_ARRAY_TASK_COUNT");
  ASSERT_EQ(slurm.exit_code, 0) << slurm.output;
  EXPECT_EQ(lines_of(dir / "a.jsonl").size(), 3u);
  EXPECT_EQ(lines_of(dir / "b.jsonl").size(), 2u);

  const auto merged = run_cubsim("batch-merge --out " + (dir / "merged.jsonl").string() + " " +
                                 (dir / "a.jsonl").string() + " " + (dir / "b.jsonl").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const auto merged_lines = lines_of(dir / "merged.jsonl");
  ASSERT_EQ(merged_lines.size(), 5u);
  for (size_t k = 0; k < merged_lines.size(); ++k) EXPECT_EQ(merged_lines[k]["episode"], k);
  EXPECT_EQ(by_episode(merged_lines), by_episode(lines_of(dir / "all.jsonl")));
  EXPECT_NE(merged.output.find("crasher.lucky"), std::string::npos) << merged.output;
}

}  // namespace
