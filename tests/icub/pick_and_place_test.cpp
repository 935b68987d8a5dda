// The pick-and-place analysis, quick version: the first seconds of worlds/pick_and_place at home
// (the full 44 s routine is the world itself; docs/icub.md has its figures), and bad keyframes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CommandResult {
  int status = -1;
  std::string output;
};

CommandResult cubsim(const std::string& arguments) {
  CommandResult run;
  FILE* pipe = popen((std::string(CUBSIM_EXE) + " " + arguments + " 2>&1").c_str(), "r");
  std::array<char, 4096> buffer;
  size_t n = 0;
  while (pipe && (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    run.output.append(buffer.data(), n);
  run.status = pipe ? pclose(pipe) : -1;
  return run;
}

const std::string kWorld = std::string(WORLDS_DIR) + "/pick_and_place.world.xml";

}  // namespace

// At home nothing may press on the table or the cube: every recorded joint stays well inside
// its effort limit (the arms once started trapped under the table, all at their limits).
TEST(PickAndPlace, AtHomeTheArmsAreFreeAndTheResultsAreWritten) {
  const auto dir = std::filesystem::path(SCRATCH_DIR) / "pick_and_place";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const CommandResult run = cubsim("run " + kWorld + " --duration 4 --report " + (dir / "r.json").string() +
                         " --output " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << run.output;
  std::ifstream in(dir / "r.json");
  const nlohmann::json m = nlohmann::json::parse(in)["metrics"]["pick_and_place"];
  const nlohmann::json& peak = m["peak_torque_nm"];
  ASSERT_EQ(peak.size(), 8u) << m.dump();
  EXPECT_LT(peak["trunk_pitch"].get<double>(), 24) << "limit 48 N m";
  EXPECT_LT(peak["shoulder_pitch"].get<double>(), 20) << "limit 40 N m";
  EXPECT_LT(peak["elbow"].get<double>(), 10) << "limit 20 N m";
  EXPECT_EQ(m["object_lifted"], false);
  EXPECT_LT(m["object_displacement_m"].get<double>(), 0.001);
  EXPECT_TRUE(m["robot_contacts"].empty()) << m["robot_contacts"].dump();
  for (const char* file : {"torques.csv", "torques_trunk_arm.png", "torques_wrist.png"})
    EXPECT_GT(std::filesystem::file_size(dir / "out" / file), 100u) << file;
}

TEST(PickAndPlace, BadKeyframesAreRefusedNamingTheParameter) {
  const CommandResult missing =
      cubsim("run " + kWorld + " --duration 0.1 --set 'pick_and_place.key_3=22.5 grasp 10 0'");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.output.find("key_3"), std::string::npos) << missing.output;
  const CommandResult backwards =
      cubsim("run " + kWorld +
             " --duration 0.1 --set 'pick_and_place.key_3=1.0 grasp 10 0 0 -9 0 19 80 0 0 0'");
  EXPECT_NE(backwards.status, 0);
  EXPECT_NE(backwards.output.find("key_"), std::string::npos) << backwards.output;
}
