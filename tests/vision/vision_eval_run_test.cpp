// The vision plugin in the real cubsim executable (no DISPLAY): worlds/vision_eval.world.xml,
// measured by vision_eval against the simulator's truth. The world runs 300 random scenes; the
// tests run a quick version of it (fewer scenes, the same goals).
#include <gtest/gtest.h>

#include "../integration/run_cubsim.hpp"

namespace {

using cubsim::testing::read_json;
using cubsim::testing::run_cubsim;
using cubsim::testing::scratch;

const std::string kWorld = std::string(CUBSIM_WORLDS_DIR) + "/vision_eval.world.xml";

nlohmann::json run_eval(const std::string& name, const std::string& overrides) {
  const auto dir = scratch(name);
  const auto report = dir / "report.json";
  const auto outcome = run_cubsim("run " + kWorld + " " + overrides + " --report " +
                                  report.string() + " --output " + dir.string());
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "vision_eval.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "vision_eval_scenes.csv"));
  return read_json(report)["metrics"];
}

// The issue's goals on 24 random scenes, three of them with a gaze trial.
TEST(VisionEvalRun, MeetsEveryIssueGoal) {
  const auto metrics =
      run_eval("vision_eval_goals", "--set vision_eval.scenes=24 --set vision_eval.gaze_every=8");
  const auto& eval = metrics["vision_eval"];
  ASSERT_EQ(eval["scenes"].get<double>(), 24) << eval.dump(1);
  EXPECT_GE(eval["objects_placed"].get<double>(), 24) << eval.dump(1);
  EXPECT_GE(eval["count_accuracy"].get<double>(), 0.95) << eval.dump(1);
  EXPECT_LE(eval["position_error_median_m"].get<double>(), 0.01) << eval.dump(1);
  EXPECT_LE(eval["position_error_p95_m"].get<double>(), 0.03) << eval.dump(1);
  EXPECT_GE(eval["colour_accuracy"].get<double>(), 0.99) << eval.dump(1);
  EXPECT_GE(eval["roundness_accuracy"].get<double>(), 0.95) << eval.dump(1);
  EXPECT_EQ(eval["gaze_trials"].get<double>(), 3) << eval.dump(1);
  EXPECT_EQ(eval["gaze_settled_fraction"].get<double>(), 1.0) << eval.dump(1);
  EXPECT_LE(eval["gaze_settle_s"].get<double>(), 1.0) << eval.dump(1);
  // 30 stereo frames a second on one core: at most 33 ms of CPU per frame.
  EXPECT_LE(metrics["vision"]["frame_ms"].get<double>(), 33.0) << metrics["vision"].dump(1);
}

TEST(VisionEvalRun, BrokenInputIsRefusedWithItsName) {
  const auto unknown =
      run_cubsim("run " + kWorld + " --duration 0.1 --set vision_eval.objects=no_such_thing");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("no object 'no_such_thing'"), std::string::npos) << unknown.output;
  const auto gap = run_cubsim("run " + kWorld + " --duration 0.1 --set vision.max_ray_gap=-1");
  EXPECT_NE(gap.exit_code, 0);
  EXPECT_NE(gap.output.find("max_ray_gap"), std::string::npos) << gap.output;
  const auto area =
      run_cubsim("run " + kWorld + " --duration 0.1 --set \"vision_eval.area=1 0 0 1\"");
  EXPECT_NE(area.exit_code, 0);
  EXPECT_NE(area.output.find("area"), std::string::npos) << area.output;
}

}  // namespace

namespace {

// The enactive scene (worlds/enactive.world.xml's robot pose, objects and colour classes): every
// one of its eight objects seen with its colour class, and of each colour the ball rounder than
// the cube, as the task sequencer's rule has it.
TEST(VisionEvalRun, SeesTheEnactiveScene) {
  const auto dir = scratch("enactive_scene");
  const auto report = dir / "report.json";
  const auto outcome = run_cubsim("run " + std::string(CUBSIM_TEST_WORLDS_DIR) +
                                  "/enactive_scene.world.xml --report " + report.string() +
                                  " --output " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto eval = read_json(report)["metrics"]["vision_eval"];
  ASSERT_EQ(eval["scenes"].get<double>(), 20) << eval.dump(1);
  EXPECT_EQ(eval["ball_rounder_than_cube"].get<double>(), 1.0) << eval.dump(1);
  const auto& objects = eval["objects"];
  ASSERT_EQ(objects.size(), 8u) << eval.dump(1);
  for (const auto& [name, o] : objects.items()) {
    EXPECT_EQ(o["seen"].get<double>(), 1.0) << name;
    EXPECT_EQ(o["right_colour"].get<double>(), 1.0) << name;
  }
  // Single-shape objects are located within 2 cm (the balls partly outside the right eye).
  for (const char* name :
       {"blue_ball", "red_ball", "green_ball", "blue_cube", "red_cube", "green_cube"})
    EXPECT_LE(objects[name]["position_error_m"].get<double>(), 0.02) << name;
}

}  // namespace

namespace {

// worlds/colour_tracking.world.xml, shortened: the head keeps the moving green disc near the
// centre of both eyes; with the gaze off it drifts far out.
TEST(ColourTrackingRun, HeadKeepsTheMovingDiscCentred) {
  const auto dir = scratch("colour_tracking");
  const auto report = dir / "report.json";
  const std::string world = std::string(CUBSIM_WORLDS_DIR) + "/colour_tracking.world.xml";
  const auto outcome = run_cubsim("run " + world + " --duration 5 --report " + report.string() +
                                  " --output " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "colour_tracking.png"));
  const auto tracking = read_json(report)["metrics"]["colour_tracking"];
  ASSERT_GT(tracking["samples"].get<double>(), 60) << tracking.dump(1);
  EXPECT_LE(tracking["tracking_error_median_px"].get<double>(), 10) << tracking.dump(1);
  EXPECT_LE(tracking["tracking_error_max_px"].get<double>(), 20) << tracking.dump(1);

  const auto still = run_cubsim("run " + world + " --duration 5 --set vision.gaze=false --report " +
                                report.string() + " --output " + dir.string());
  ASSERT_EQ(still.exit_code, 0) << still.output;
  EXPECT_GE(read_json(report)["metrics"]["colour_tracking"]["tracking_error_max_px"].get<double>(),
            40);
}

TEST(ColourTrackingRun, BrokenScreenIsRefusedWithItsName) {
  const std::string world = std::string(CUBSIM_WORLDS_DIR) + "/colour_tracking.world.xml";
  const auto outcome =
      run_cubsim("run " + world + " --duration 0.1 --set \"colour_tracking.screen_pose=1 2\"");
  EXPECT_NE(outcome.exit_code, 0);
  EXPECT_NE(outcome.output.find("screen_pose"), std::string::npos) << outcome.output;
}

}  // namespace
