// Joint motors: position (PID on the velocity motor), velocity and torque modes, effort
// limits and joint limits, on one arm hinged to the world.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "arm.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

JointCommand command(int32_t mode, double value, double ref_speed = 0) {
  JointCommand c;
  c.names = {"elbow"};
  c.modes = {mode};
  c.values = {value};
  c.ref_speed = {ref_speed};
  return c;
}

JointState state(const PhysicsHarness& harness) {
  return harness.latest<JointState>("/arm/state").value();
}

}  // namespace

TEST(JointControl, PositionModeReachesTargetWithinHalfADegreeAndHoldsItUnderGravity) {
  SceneBuilder builder = arm_scene({});
  PhysicsHarness harness;
  harness.build(builder.scene());
  const double target = 0.5;
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_POSITION, target));
  harness.step(3000);
  EXPECT_NEAR(state(harness).position[0], target, 0.5 * kDegree);
  double worst = 0, effort = 0;
  for (int i = 0; i < 2000; ++i) {
    harness.step();
    worst = std::max(worst, std::abs(state(harness).position[0] - target));
    effort += state(harness).effort[0] / 2000;
  }
  EXPECT_LT(worst, 0.5 * kDegree) << "worst error while holding " << worst / kDegree << " deg";
  // Holding needs the gravity torque m g L cos(q), which the state reports as effort (on
  // average: QuickStep's iterative solution jitters from step to step).
  const double holding = kMass * 9.81 * kArm * std::cos(target);
  EXPECT_NEAR(effort, holding, 0.03 * holding);
  RecordProperty("hold_error_deg", std::to_string(worst / kDegree));
}

TEST(JointControl, PositionModeHonoursTheReferenceSpeed) {
  SceneBuilder builder = arm_scene({{0, 0, 1}});
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_POSITION, 1.0, 0.2));
  double fastest = 0;
  for (int i = 0; i < 2000; ++i) {
    harness.step();
    fastest = std::max(fastest, std::abs(state(harness).velocity[0]));
  }
  EXPECT_LE(fastest, 0.2 * 1.2);  // the target speed is clamped; the solver adds some jitter
  EXPECT_NEAR(state(harness).position[0], 0.4, 0.01);  // 2 s at 0.2 rad/s
}

TEST(JointControl, EffortLimitIsRespected) {
  ArmOptions weak;
  weak.effort = 1.0;  // holding the arm horizontal needs 2.45 N m
  SceneBuilder builder = arm_scene(weak);
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_POSITION, 0.0));
  double largest = 0;
  for (int i = 0; i < 500; ++i) {
    harness.step();
    largest = std::max(largest, std::abs(state(harness).effort[0]));
  }
  EXPECT_LE(largest, 1.0 + 1e-6);
  EXPECT_GT(largest, 0.99);
  EXPECT_LT(state(harness).position[0], -0.3);  // the arm sags
}

TEST(JointControl, VelocityModeReachesItsSpeed) {
  SceneBuilder builder = arm_scene({{0, 0, 1}});
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_VELOCITY, 1.5));
  harness.step(500);
  EXPECT_NEAR(state(harness).velocity[0], 1.5, 0.015);
  const double before = state(harness).position[0];
  harness.step(500);
  EXPECT_NEAR(state(harness).position[0] - before, 0.75, 0.01);
}

TEST(JointControl, TorqueModeGivesTheAnalyticAngularAcceleration) {
  SceneBuilder builder = arm_scene({{0, 0, 1}});
  PhysicsHarness harness;
  harness.build(builder.scene());
  const double torque = 0.5;
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_TORQUE, torque));
  harness.step(500);
  const double inertia = kMass * kArm * kArm + kBobInertia;
  EXPECT_NEAR(state(harness).velocity[0] / (torque / inertia * 0.5), 1.0, 0.01);
  EXPECT_NEAR(state(harness).effort[0], torque, 1e-6);
}

TEST(JointControl, TorqueModeIsClampedToTheEffortLimit) {
  ArmOptions options{{0, 0, 1}};
  options.effort = 0.2;
  SceneBuilder builder = arm_scene(options);
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_TORQUE, 5.0));
  harness.step(10);
  EXPECT_NEAR(state(harness).effort[0], 0.2, 1e-6);
}

TEST(JointControl, HingeStopsAtItsLimits) {
  ArmOptions options{{0, 0, 1}};
  options.limits = true;
  options.lower = -0.3;
  options.upper = 0.4;
  SceneBuilder builder = arm_scene(options);
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_TORQUE, 1.0));
  double highest = -1;
  for (int i = 0; i < 2000; ++i) {
    harness.step();
    highest = std::max(highest, state(harness).position[0]);
  }
  EXPECT_NEAR(state(harness).position[0], 0.4, 0.01);
  EXPECT_LT(highest, 0.4 + 0.02);
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_VELOCITY, -3.0));
  harness.step(2000);
  EXPECT_NEAR(state(harness).position[0], -0.3, 0.01);
}

TEST(JointControl, SliderFallsOntoItsLowerLimit) {
  ArmOptions options{{0, 0, 1}, CUBSIM_JOINT_PRISMATIC};
  options.limits = true;
  options.lower = -0.2;
  options.upper = 0.2;
  SceneBuilder builder = arm_scene(options);
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.step(1000);  // idle: gravity pulls the slider down its axis
  EXPECT_NEAR(state(harness).position[0], -0.2, 0.005);
  harness.publish("/arm/command", command(CUBSIM_JOINT_MODE_POSITION, 0.1));
  harness.step(2000);
  EXPECT_NEAR(state(harness).position[0], 0.1, 1e-3);
  EXPECT_NEAR(state(harness).effort[0], kMass * 9.81, 0.03 * kMass * 9.81);
}

TEST(JointControl, CommandsWithoutNamesAddressJointsInStateOrder) {
  SceneBuilder builder = arm_scene({{0, 0, 1}});
  PhysicsHarness harness;
  harness.build(builder.scene());
  JointCommand c = command(CUBSIM_JOINT_MODE_VELOCITY, -1.0);
  c.names.clear();
  harness.publish("/arm/command", c);
  harness.step(300);
  EXPECT_NEAR(state(harness).velocity[0], -1.0, 0.01);
}

TEST(JointControl, CommandNamingAnUnknownJointStopsWithItsName) {
  SceneBuilder builder = arm_scene({});
  PhysicsHarness harness;
  harness.build(builder.scene());
  JointCommand c = command(CUBSIM_JOINT_MODE_POSITION, 0.1);
  c.names = {"wrist"};
  harness.publish("/arm/command", c);
  try {
    harness.step();
    FAIL() << "an unknown joint was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'wrist'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("elbow"), std::string::npos) << e.what();
  }
}

}  // namespace cubsim::test
