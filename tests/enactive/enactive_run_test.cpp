// The enactive plugins in the real cubsim executable, on the grounding, demo and evaluation
// worlds, judged from the simulator's truth by the experimenter plugin. Runs from the repository
// root, where the worlds' model paths (models/...) resolve.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../integration/run_cubsim.hpp"

using cubsim::testing::read_json;
using cubsim::testing::run_cubsim;
using cubsim::testing::scratch;

namespace {

// Runs `world` (a file of worlds/) with `options`, its report and output in the scratch folder
// `name`; the report, or null when the run failed (the failure already recorded).
nlohmann::json run_world(const std::string& world, const std::string& name,
                         const std::string& options) {
  const auto dir = scratch(name);
  const auto out =
      run_cubsim(std::string("run ") + CUBSIM_WORLDS_DIR + "/" + world + " " + options +
                 " --report " + (dir / "r.json").string() + " --output " + (dir / "out").string());
  EXPECT_EQ(out.exit_code, 0) << out.output;
  if (out.exit_code != 0) return nullptr;
  return read_json(dir / "r.json");
}

nlohmann::json run_grounding(const std::string& name, const std::string& options) {
  return run_world("grounding.world.xml", name, options);
}

}  // namespace

TEST(EnactiveRun, NothingHappensWithoutACommandEvenWithCubesInView) {
  const auto r = run_grounding("silent", "--duration 3 --set microphone.say=");
  const auto& m = r["metrics"];
  EXPECT_EQ(m["task_sequencer"]["commands_heard"], 0);
  EXPECT_TRUE(m["task_sequencer"]["phases"].empty());
  EXPECT_EQ(m["task_sequencer"]["outcome"], "no command heard");
  EXPECT_EQ(m["goal_selection"]["decisions"], 0);
  EXPECT_GT(m["vision"]["frames"].get<double>(), 30);  // it was looking all along
}

TEST(EnactiveRun, HearingBlueCubeTheRobotFixatesTheBlueCube) {
  const auto r = run_grounding("blue",
                               "--duration 5 --set \"microphone.say=1.0|en-gb+m3|blue cube\" "
                               "--set \"experimenter.command=blue cube\"");
  const auto& m = r["metrics"];
  EXPECT_EQ(m["task_sequencer"]["command"], "blue cube");
  EXPECT_EQ(m["task_sequencer"]["goal"], "idle");
  EXPECT_EQ(m["experimenter"]["episodes"], 1);
  EXPECT_EQ(m["experimenter"]["success_rate"], 1.0) << m["experimenter"].dump();
  EXPECT_EQ(m["experimenter"]["wrong_object_rate"], 0.0);
}

// The README's main job: on "drop blue cube into basket" every phase runs in order and the truth
// finds the blue cube in the basket at the end.
TEST(EnactiveRun, TheDemoDropsTheBlueCubeIntoTheBasket) {
  const auto r = run_world("enactive.world.xml", "demo", "");
  ASSERT_FALSE(r.is_null());
  const auto& m = r["metrics"];
  EXPECT_EQ(m["task_sequencer"]["goal"], "drop");
  EXPECT_EQ(m["task_sequencer"]["outcome"], "completed");
  std::vector<std::string> phases;
  for (const auto& phase : m["task_sequencer"]["phases"]) {
    phases.push_back(phase["name"].get<std::string>());
  }
  const std::vector<std::string> in_order = {"reach",        "grasp",   "lift", "find_basket",
                                             "reach_basket", "release", "home", "done"};
  auto at = phases.begin();
  for (const auto& name : in_order) {
    at = std::find(at, phases.end(), name);
    EXPECT_NE(at, phases.end()) << "phase " << name << " missing or out of order";
  }
  EXPECT_EQ(m["experimenter"]["success_rate"], 1.0) << m["experimenter"].dump();
}

// The motor side on its own: two random layouts, the commands given as text (no speech); each
// named object within the learnt reach, judged from the truth.
TEST(EnactiveRun, CommandsGivenAsTextAreCarriedOutInRandomLayouts) {
  const auto r = run_world("enactive_eval.world.xml", "text",
                           "--set enactive_eval.episodes=2 --set enactive_eval.hear=text "
                           "--set \"enactive_eval.command=grasp red cube; reach blue cube\"");
  ASSERT_FALSE(r.is_null());
  const auto& m = r["metrics"]["enactive_eval"];
  EXPECT_EQ(m["episodes"], 2);
  EXPECT_EQ(m["heard_right_rate"], 1.0) << m.dump();
  EXPECT_EQ(m["goal_selection_accuracy"], 1.0) << m.dump();
  EXPECT_GE(m["success_rate"].get<double>(), 0.5) << m.dump();
  EXPECT_EQ(m["wrong_object_rate"], 0.0) << m.dump();
}

// The robot's own verdict agrees with the truth: a ball that the hand pushes away instead of
// lifting (the grasp does not hold balls from the table, docs/enactive.md) is seen left on the
// table, so the sequence does not end "completed" with the hand empty over the basket.
TEST(EnactiveRun, ADropEndsCompletedOnlyWhenTheObjectIsInTheBasket) {
  const auto r = run_world("enactive_eval.world.xml", "ball",
                           "--set enactive_eval.episodes=1 --set enactive_eval.hear=text "
                           "--set task_sequencer.grasp_attempts=1 "
                           "--set \"enactive_eval.command=drop red ball into basket\"");
  ASSERT_FALSE(r.is_null());
  const auto& m = r["metrics"];
  ASSERT_EQ(m["enactive_eval"]["episodes"], 1);
  const bool in_basket = m["enactive_eval"]["success_rate"].get<double>() == 1.0;
  EXPECT_EQ(m["task_sequencer"]["outcome"] == "completed", in_basket) << m["task_sequencer"].dump();
}

TEST(EnactiveRun, BadEvaluationAndSearchSettingsStopTheRunNamingThem) {
  const std::string world = std::string("run ") + CUBSIM_WORLDS_DIR + "/enactive_eval.world.xml ";
  const auto hear = run_cubsim(world + "--duration 0.01 --set enactive_eval.hear=shout");
  EXPECT_NE(hear.exit_code, 0);
  EXPECT_NE(hear.output.find("hear 'shout'"), std::string::npos) << hear.output;
  const auto model = run_cubsim(world +
                                "--duration 0.01 --set enactive_eval.hear=text "
                                "--set enactive_eval.speech_model=models/none.speech-model");
  EXPECT_NE(model.exit_code, 0);
  EXPECT_NE(model.output.find("speech_model"), std::string::npos) << model.output;
  const auto postures =
      run_cubsim(world + "--duration 0.01 --set \"task_sequencer.search_postures=-38 0 -18\"");
  EXPECT_NE(postures.exit_code, 0);
  EXPECT_NE(postures.output.find("search_postures"), std::string::npos) << postures.output;
  const auto first = run_cubsim(world + "--duration 0.01 --set enactive_eval.first_episode=-3");
  EXPECT_NE(first.exit_code, 0);
  EXPECT_NE(first.output.find("first_episode"), std::string::npos) << first.output;
  const auto sightings =
      run_cubsim(world + "--duration 0.01 --set task_sequencer.basket_sightings=-1");
  EXPECT_NE(sightings.exit_code, 0);
  EXPECT_NE(sightings.output.find("basket_sightings"), std::string::npos) << sightings.output;
}
