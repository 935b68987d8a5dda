// The cubsim command line, end to end on real worlds.
#include <gtest/gtest.h>

#include "run_cubsim.hpp"

namespace cubsim::testing {
namespace {

const std::string kWorlds = WORLDS_DIR;
const std::string kTestWorlds = TEST_WORLDS_DIR;

TEST(Cli, VersionNamesThePluginAbi) {
  const Outcome o = run_cubsim("--version");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.output, "cubsim 0.1.0 (plugin ABI 1.2)\n");
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* command : {"run", "check", "plugins", "describe"}) {
    const Outcome o = run_cubsim(std::string(command) + " --help");
    EXPECT_EQ(o.exit_code, 0) << command;
    EXPECT_NE(o.output.find("Usage"), std::string::npos) << command << ": " << o.output;
  }
}

TEST(Cli, FallingObjectsReportHasTheKeys) {
  const auto dir = scratch("falling");
  const Outcome o =
      run_cubsim("-q run " + kWorlds + "/falling_objects.world.xml --duration 2 --report " +
                 (dir / "r.json").string() + " --output " + dir.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto r = read_json(dir / "r.json");
  for (const char* key : {"world", "seed", "steps", "sim_time_s", "wall_time_s", "real_time_factor",
                          "plugins", "metrics"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_EQ(r["world"], "falling_objects");
  EXPECT_NEAR(r["sim_time_s"].get<double>(), 2.0, 1e-9);
  EXPECT_GT(r["real_time_factor"].get<double>(), 0.0);
  for (const auto& p : r["plugins"])
    for (const char* key : {"name", "version", "abi", "file"}) EXPECT_TRUE(p.contains(key)) << key;
  const auto& physics = r["metrics"]["physics"];
  EXPECT_GT(physics["mean_contacts_per_step"].get<double>(), 0.0);
  EXPECT_FALSE(physics["final_positions"].empty());
}

TEST(Cli, PlaceBodyPutsAnObjectAtRestAndRefusesRobotLinks) {
  const auto dir = scratch("place");
  const Outcome o =
      run_cubsim("-q run " + kTestWorlds + "/place_object.world.xml --duration 0.6 --report " +
                 (dir / "r.json").string() + " --output " + dir.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto report = read_json(dir / "r.json");
  const auto& m = report["metrics"]["place_object"];
  EXPECT_NEAR(m["x"].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(m["y"].get<double>(), 1.0, 1e-9);
  // One physics step of free fall from rest: g dt^2 = 9.81e-6 m at most.
  EXPECT_NEAR(m["z"].get<double>(), 2.0, 2e-5);
  EXPECT_EQ(m["link_refused"].get<double>(), 1.0);
}

TEST(Cli, CompoundObjectsComeToRestOnTheirSolids) {
  const auto dir = scratch("compound");
  const Outcome o =
      run_cubsim("-q run " + kTestWorlds + "/compound_drop.world.xml --duration 3 --report " +
                 (dir / "r.json").string() + " --output " + dir.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto report = read_json(dir / "r.json");
  const auto& at = report["metrics"]["physics"]["final_positions"];
  EXPECT_NEAR(at["dumbbell"][2].get<double>(), 0.1, 2e-3);
  EXPECT_NEAR(at["dumbbell"][0].get<double>(), 0.0, 1e-2) << "it falls straight, without rolling";
  EXPECT_NEAR(at["tower"][2].get<double>(), 0.05, 2e-3);
}

TEST(Cli, SameSeedGivesByteIdenticalTrajectories) {
  std::string digests[3];
  const char* seeds[3] = {"5", "5", "6"};
  for (int i = 0; i < 3; ++i) {
    const auto dir = scratch("determinism" + std::to_string(i));
    const Outcome o = run_cubsim(
        "-q run " + kTestWorlds + "/recorded_pendulum.world.xml --duration 3 --seed " + seeds[i] +
        " --report " + (dir / "r.json").string() + " --output " + dir.string());
    ASSERT_EQ(o.exit_code, 0) << o.output;
    const auto r = read_json(dir / "r.json");
    EXPECT_GT(r["metrics"]["recorder"]["rows"].get<double>(), 100);
    digests[i] = r["metrics"]["recorder"]["digest"];
  }
  EXPECT_EQ(digests[0], digests[1]);
  EXPECT_NE(digests[0], digests[2]) << "the seed does not reach the random push";
}

TEST(Cli, UnknownPluginListsEveryFolderSearched) {
  const Outcome o = run_cubsim("check " + kTestWorlds + "/unknown_plugin.world.xml");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(
      o.output.find("unknown_plugin.world.xml:5: plugin 'no_such_plugin' not found. Searched:"),
      std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("no_such_plugin.so"), std::string::npos) << o.output;
}

TEST(Cli, UnknownParameterIsNamedWithItsLine) {
  const Outcome o = run_cubsim("check " + kTestWorlds + "/unknown_param.world.xml");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.output.find("unknown_param.world.xml:6: plugin 'recorder' (port_recorder) has no "
                          "parameter 'prots'"),
            std::string::npos)
      << o.output;
}

TEST(Cli, SetOverridesAParameter) {
  const Outcome o =
      run_cubsim("check " + kTestWorlds + "/unknown_param.world.xml --set recorder.prots=");
  EXPECT_NE(o.exit_code,
            0);  // still unknown: --set cannot invent parameters a plugin does not read
  const Outcome bad = run_cubsim("check " + kWorlds + "/pendulum.world.xml --set nobody.x=1");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("nobody"), std::string::npos) << bad.output;
}

TEST(Cli, BlowUpStopsTheRunNamingTheBody) {
  const auto dir = scratch("blowup");
  const Outcome o =
      run_cubsim("-q run " + kTestWorlds + "/blow_up.world.xml --duration 1 --report " +
                 (dir / "r.json").string());
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.output.find("physics blew up: body 'rocket'"), std::string::npos) << o.output;
  const auto r = read_json(dir / "r.json");
  EXPECT_EQ(r["status"], "failed");
  EXPECT_LT(r["sim_time_s"].get<double>(), 1.0);
}

TEST(Cli, PluginsListsTheBundledOnes) {
  const Outcome o = run_cubsim("plugins --json");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto listing = nlohmann::json::parse(o.output);
  bool physics = false;
  for (const auto& p : listing["plugins"])
    if (p["name"] == "physics_ode") physics = p["kind"] == "physics" && p["abi"] == "1.2";
  EXPECT_TRUE(physics) << o.output;
}

TEST(Cli, BadCommandLinesFailWithAMessage) {
  EXPECT_NE(run_cubsim("run").exit_code, 0);
  EXPECT_NE(run_cubsim("run /nonexistent.world.xml").exit_code, 0);
  EXPECT_NE(run_cubsim("run " + kWorlds + "/pendulum.world.xml --steps 5 --duration 1").exit_code,
            0);
  EXPECT_NE(run_cubsim("frobnicate").exit_code, 0);
}

}  // namespace
}  // namespace cubsim::testing
