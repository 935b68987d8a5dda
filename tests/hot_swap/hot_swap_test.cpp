// Hot swap through the real executable: state, step count and random stream survive a swap
// bit for bit; 100 swaps keep memory flat; incompatible libraries are refused while the old
// instance runs on; a library replaced on disk is swapped in by --watch.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <thread>

#include "run_cubsim.hpp"

namespace {

using cubsim::testing::read_json;
using cubsim::testing::run_cubsim;
using cubsim::testing::scratch;
namespace fs = std::filesystem;

const fs::path kRoot = SWAP_PLUGIN_ROOT;
const std::string kV1 = (kRoot / "v1" / "swap_learner.so").string();
const std::string kV2 = (kRoot / "v2" / "swap_learner.so").string();
const std::string kV3 = (kRoot / "v3" / "swap_learner.so").string();
const std::string kNotAPlugin = (kRoot / "bad" / "not_a_plugin.so").string();

nlohmann::json run_learning(const fs::path& dir, const std::string& name,
                            const std::string& extra) {
  const fs::path report = dir / (name + ".json");
  const auto outcome =
      run_cubsim(std::string("-q run ") + SWAP_WORLD + " --steps 2000 --report " + report.string() +
                 " --output " + (dir / name).string() + " " + extra);
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  return read_json(report);
}

// What the learner's state is made of; everything but its version string.
nlohmann::json learned(const nlohmann::json& report) {
  nlohmann::json m = report["metrics"]["learner"];
  return {m["weights_digest"], m["draws_digest"], m["training_steps"], m["last_error"]};
}

TEST(HotSwap, NothingLearnedIsLost) {
  const fs::path dir = scratch("nothing_lost");
  const nlohmann::json plain = run_learning(dir, "plain", "");
  const nlohmann::json swapped = run_learning(dir, "swapped", "--swap-at 1.0 learner " + kV2);
  const nlohmann::json other_seed = run_learning(dir, "other_seed", "--seed 12");

  EXPECT_EQ(learned(plain), learned(swapped));
  EXPECT_NE(learned(plain), learned(other_seed));  // the digests do see a change
  EXPECT_EQ(plain["metrics"]["learner"]["training_steps"], 2000);
  EXPECT_EQ(plain["metrics"]["learner"]["version"], "1.0.0");
  EXPECT_EQ(swapped["metrics"]["learner"]["version"], "2.0.0");

  ASSERT_EQ(swapped["swaps"].size(), 1u);
  const nlohmann::json& swap = swapped["swaps"][0];
  EXPECT_DOUBLE_EQ(swap["sim_time_s"].get<double>(), 1.0);
  EXPECT_EQ(swap["instance"], "learner");
  EXPECT_EQ(swap["old_version"], "1.0.0");
  EXPECT_EQ(swap["new_version"], "2.0.0");
  EXPECT_GT(swap["state_bytes"].get<uint64_t>(), 100u);
  EXPECT_EQ(swapped["plugins"][1]["version"], "2.0.0");
  EXPECT_EQ(swapped["plugins"][1]["steps"], 2000);
}

TEST(HotSwap, HundredSwapsKeepMemoryFlat) {
  const fs::path dir = scratch("hundred");
  std::string schedule;
  for (int k = 1; k <= 100; ++k)
    schedule += " --swap-at " + std::to_string(0.015 * k) + " learner " + (k % 2 ? kV2 : kV1);
  const nlohmann::json plain = run_learning(dir, "plain", "");
  const nlohmann::json swapped = run_learning(dir, "swapped", schedule);

  ASSERT_EQ(swapped["swaps"].size(), 100u);
  EXPECT_TRUE(swapped["swap_refusals"].empty());
  EXPECT_EQ(learned(plain), learned(swapped));
  // Retired copies are released, so neither the heap nor the mapped code may grow with swaps
  // (one more mapped copy of the library would be about 80 KiB). The first ten swaps warm the
  // allocator and fault in the kit's shared pages.
  const auto memory = [&](int swap, const char* kind) {
    return swapped["swaps"][swap]["resident"][kind].get<int64_t>();
  };
  const int64_t anonymous_growth = memory(99, "anonymous_kib") - memory(9, "anonymous_kib");
  const int64_t file_growth = memory(99, "file_kib") - memory(9, "file_kib");
  EXPECT_LT(anonymous_growth, 512) << "KiB of heap and library data over 90 swaps";
  EXPECT_LT(file_growth, 256) << "KiB of mapped library code over 90 swaps";
  std::cout << "90 swaps: resident anonymous +" << anonymous_growth << " KiB, file-backed +"
            << file_growth << " KiB\n";
}

TEST(HotSwap, IncompatibleLibrariesAreRefusedAndTheOldOneRunsOn) {
  const fs::path dir = scratch("refused");
  const nlohmann::json plain = run_learning(dir, "plain", "");
  const nlohmann::json refused = run_learning(
      dir, "refused",
      "--swap-at 0.2 learner " + kNotAPlugin + " --swap-at 0.4 learner " + kV3 +
          " --swap-at 0.6 learner " + PHYSICS_LIBRARY + " --swap-at 0.8 physics " + kV2);

  EXPECT_TRUE(refused["swaps"].empty());
  ASSERT_EQ(refused["swap_refusals"].size(), 4u);
  const auto reason = [&](int i) {
    return refused["swap_refusals"][i]["reason"].get<std::string>();
  };
  EXPECT_NE(reason(0).find("does not export the entry point"), std::string::npos) << reason(0);
  EXPECT_NE(reason(1).find("reads state versions 2 to 2, not version 1"), std::string::npos)
      << reason(1);
  EXPECT_NE(reason(2).find("is plugin 'physics_ode'"), std::string::npos) << reason(2);
  EXPECT_NE(reason(3).find("physics backend"), std::string::npos) << reason(3);
  EXPECT_EQ(refused["metrics"]["learner"]["version"], "1.0.0");
  EXPECT_EQ(learned(plain), learned(refused));
}

TEST(HotSwap, WatchSwapsInALibraryReplacedOnDisk) {
  const fs::path dir = scratch("watch");
  const fs::path watched = dir / "plugins";
  fs::create_directories(watched);
  fs::copy_file(kV1, watched / "swap_learner.so");
  const nlohmann::json plain = run_learning(dir, "plain", "");

  std::thread rebuild([&] {
    // Replace the file only once the run has loaded it, however slow the machine is.
    for (int i = 0; i < 600 && !fs::exists(dir / "watched" / "started"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    // As a linker does: write a new file, then move it over the old name.
    fs::copy_file(kV2, watched / "swap_learner.so.new");
    fs::rename(watched / "swap_learner.so.new", watched / "swap_learner.so");
  });
  const nlohmann::json swapped =
      run_learning(dir, "watched", "--watch --realtime --plugin-path " + watched.string());
  rebuild.join();

  ASSERT_EQ(swapped["swaps"].size(), 1u) << swapped.dump(1);
  EXPECT_EQ(swapped["swaps"][0]["new_version"], "2.0.0");
  EXPECT_EQ(swapped["plugins"][1]["file"], (watched / "swap_learner.so").string());
  EXPECT_EQ(learned(plain), learned(swapped));
}

}  // namespace
