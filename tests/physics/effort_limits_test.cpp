// effort_limits: the world replaces a robot file's motor limits. The joint-control tests' arm
// (arm.hpp) held horizontal needs m g L = 2.45 N m: a robot file's 10 N m holds it, a world's 1 N m
// lets it sag with the motor at exactly that torque, and a world's 10 N m holds an arm whose file
// gives only 1 N m.
#include <gtest/gtest.h>

#include <string>

#include "arm.hpp"
#include "refusal.hpp"

namespace cubsim::test {
namespace {

SceneBuilder horizontal_arm(double file_effort) {
  ArmOptions options;
  options.effort = file_effort;
  return arm_scene(options);
}

struct Held {
  double largest_effort = 0;
  double final_angle = 0;
};

// Commands the arm to stay horizontal for 0.5 s.
Held hold_horizontal(double file_effort, PhysicsParams params) {
  SceneBuilder builder = horizontal_arm(file_effort);
  PhysicsHarness harness(params);
  harness.build(builder.scene());
  JointCommand hold;
  hold.names = {"elbow"};
  hold.modes = {CUBSIM_JOINT_MODE_POSITION};
  hold.values = {0.0};
  hold.ref_speed = {0.0};
  harness.publish("/arm/command", hold);
  Held held;
  for (int i = 0; i < 500; ++i) {
    harness.step();
    const JointState state = harness.latest<JointState>("/arm/state").value();
    held.largest_effort = std::max(held.largest_effort, std::abs(state.effort[0]));
    held.final_angle = state.position[0];
  }
  return held;
}

}  // namespace

TEST(EffortLimits, AWorldsLowerLimitLetsTheArmSagWithTheMotorAtThatTorque) {
  const Held file = hold_horizontal(10, {});
  EXPECT_GT(file.final_angle, -0.01);  // 10 N m hold it
  const Held world = hold_horizontal(10, {{"effort_limits", "arm/elb*=1"}});
  EXPECT_LE(world.largest_effort, 1.0 + 1e-6);
  EXPECT_GT(world.largest_effort, 0.99);
  EXPECT_LT(world.final_angle, -0.3);
}

TEST(EffortLimits, AWorldsHigherLimitHoldsWhatTheFileCannot) {
  EXPECT_LT(hold_horizontal(1, {}).final_angle, -0.3);
  const Held world = hold_horizontal(1, {{"effort_limits", "arm/elbow=10 arm/*=0.5"}});
  EXPECT_GT(world.final_angle, -0.01);  // the first matching entry applies
  EXPECT_GT(world.largest_effort, 2.4);
}

TEST(EffortLimits, MalformedEntriesAreRefusedNamingThem) {
  expect_configure_refused({{"effort_limits", "arm/elbow"}}, {"effort_limits", "PATTERN=VALUE"});
  expect_configure_refused({{"effort_limits", "=2"}}, {"effort_limits", "PATTERN=VALUE"});
  expect_configure_refused({{"effort_limits", "arm/elbow=strong"}}, {"effort_limits", "strong"});
  expect_configure_refused({{"effort_limits", "arm/elbow=0"}}, {"effort_limits", "(0, 1000]"});
  expect_configure_refused({{"effort_limits", "arm/elbow=-1"}}, {"effort_limits", "-1"});
  expect_configure_refused({{"effort_limits", "arm/elbow=nan"}}, {"effort_limits", "nan"});
  expect_configure_refused({{"effort_limits", "arm/elbow=5000"}}, {"effort_limits", "5000"});
}

TEST(EffortLimits, APatternMatchingNoJointIsRefusedNamingIt) {
  SceneBuilder builder = horizontal_arm(10);
  expect_build_refused({{"effort_limits", "arm/knee=2"}}, builder.scene(),
                       {"effort_limits", "arm/knee", "matches no moving joint"});
}

}  // namespace cubsim::test
