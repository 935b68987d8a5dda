// The vision plugin in the real cubsim executable (no DISPLAY): worlds/vision_eval.world.xml,
// measured by vision_eval against the simulator's truth.
#include <gtest/gtest.h>

#include "../integration/run_cubsim.hpp"

namespace {

using cubsim::testing::read_json;
using cubsim::testing::run_cubsim;
using cubsim::testing::scratch;

TEST(VisionEvalRun, FindsCountsLocatesAndFixatesTheObjects) {
  const auto dir = scratch("vision_eval");
  const auto report = dir / "report.json";
  const auto outcome =
      run_cubsim("run " + std::string(CUBSIM_WORLDS_DIR) + "/vision_eval.world.xml --report " +
                 report.string() + " --output " + dir.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto json = read_json(report);
  const auto& eval = json["metrics"]["eval"];
  const auto& vision = json["metrics"]["vision"];
  ASSERT_GT(eval["frames"].get<double>(), 5) << eval.dump(1);
  EXPECT_EQ(eval["objects_in_view"].get<double>(), 5) << eval.dump(1);
  EXPECT_GE(eval["count_accuracy"].get<double>(), 0.95) << eval.dump(1);
  EXPECT_LE(eval["position_error_median_m"].get<double>(), 0.01) << eval.dump(1);
  EXPECT_LE(eval["position_error_p95_m"].get<double>(), 0.03) << eval.dump(1);
  EXPECT_GE(eval["colour_accuracy"].get<double>(), 0.99) << eval.dump(1);
  EXPECT_GE(eval["roundness_accuracy"].get<double>(), 0.95) << eval.dump(1);
  const double settle = eval["gaze_settle_s"].get<double>();
  EXPECT_GE(settle, 0) << "the gaze never settled on the red cube: " << eval.dump(1);
  EXPECT_LE(settle, 1.0) << eval.dump(1);
  EXPECT_GT(vision["frames"].get<double>(), 10);
  EXPECT_TRUE(std::filesystem::exists(dir / "vision_eval.png"));
}

}  // namespace
