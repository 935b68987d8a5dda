#include "nmft/teacher_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

using namespace nmft;

TEST(TeacherRobot, ArmsOpenReachSidewaysAndForward) {
  const auto postures = basic_postures();
  const auto open = arm_segment_poses(postures[0]);
  // Left lower arm centre: torso half width + shoulder cube + upper arm + half the lower arm.
  EXPECT_NEAR(open[5][1], 0.25 + 0.125 + 0.75 + 0.375, 1e-12);
  EXPECT_NEAR(open[2][1], -(0.25 + 0.125 + 0.75 + 0.375), 1e-12);
  EXPECT_NEAR(open[5][2], 1.05, 1e-12);
  const auto left_front = arm_segment_poses(postures[1]);
  EXPECT_NEAR(left_front[5][0], 0.125 + 0.75 + 0.375, 1e-12);
  EXPECT_NEAR(left_front[5][1], 0.25, 1e-12);
  const auto down = arm_segment_poses(postures[4]);
  // Pointing down, the arm hangs from the shoulder cube's outer face.
  EXPECT_NEAR(down[5][2], 1.05 - (0.75 + 0.375), 1e-12);
  EXPECT_NEAR(down[5][1], 0.25 + 0.125, 1e-12);
}

TEST(TeacherRobot, PostureFeaturesAreNormalisedAndDistinct) {
  const auto postures = basic_postures();
  for (size_t a = 0; a < postures.size(); ++a) {
    const Eigen::VectorXd f = posture_features(postures[a]);
    ASSERT_EQ(f.size(), 42);
    EXPECT_GE(f.minCoeff(), 0.0);
    EXPECT_LE(f.maxCoeff(), 1.0);
    for (size_t b = a + 1; b < postures.size(); ++b)
      EXPECT_GT((f - posture_features(postures[b])).norm(), 0.1) << a << " vs " << b;
  }
}

TEST(TeacherRobot, HundredAndTwelveDistinctActionsRoundTripThroughFeatures) {
  const auto actions = two_arm_actions();
  ASSERT_EQ(actions.size(), 112u);
  std::set<std::vector<double>> distinct;
  for (const auto& a : actions) {
    const Eigen::VectorXd f = joint_features(a);
    EXPECT_GE(f.minCoeff(), 0.0);
    EXPECT_LE(f.maxCoeff(), 1.0);
    distinct.insert(std::vector<double>(f.data(), f.data() + f.size()));
    const TeacherPosture back = posture_from_joint_features(f);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(back.left[j], a.left[j], 1e-12);
      EXPECT_NEAR(back.right[j], a.right[j], 1e-12);
    }
  }
  EXPECT_EQ(distinct.size(), 112u);
}
