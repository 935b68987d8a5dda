// reference_step: erp, cfm and soft_cfm state the softness of joints and contacts at one ODE
// step, and every other step gets the same stiffness kp = e / (h0 c) and damping (1 - e) / c.
// A ball resting on a soft contact sinks m g / kp, a lever resting on its stop sags by its
// torque / kp, at 1 ms and at 2 ms alike; without the conversion they sink twice as deep at 2 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lever.hpp"
#include "refusal.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

using Params = std::initializer_list<std::pair<const std::string, std::string>>;

constexpr double kErp = 0.2;
constexpr double kSoftCfm = 1e-3;  // softer than the worlds' so the depth is a fraction of a mm
constexpr double kReferenceStep = 0.001;
constexpr double kBallMass = 10.0;
constexpr double kBallRadius = 0.1;

// The spring ODE makes of a row with ERP e and CFM c at step h (N/m or N m/rad).
double stiffness(double erp, double cfm, double step) {
  return erp / (step * cfm);
}

// How deep a heavy ball resting on the ground sinks into it (the surface layer is 0).
double resting_depth(const std::string& step, bool convert) {
  SceneBuilder builder;
  builder.ground(true);
  const int32_t ball =
      builder.object("ball", sphere(kBallRadius), at(0, 0, kBallRadius), kBallMass);
  PhysicsHarness harness({{"step", step},
                          {"solver", "full"},
                          {"erp", std::to_string(kErp)},
                          {"soft_cfm", std::to_string(kSoftCfm)},
                          {"surface_layer", "0"},
                          {"reference_step", convert ? "0.001" : "0"}});
  harness.build(builder.scene());
  harness.step(static_cast<int>(1.0 / harness.dt()));
  return kBallRadius - harness.body_pose(ball)[2];
}

constexpr double kLeverMass = 1.0;
constexpr double kLeverArm = 0.5;
constexpr double kStopAngle = 0.1;
constexpr double kJointCfm = 1e-3;

// A horizontal lever on a hinge whose stops at +-0.1 rad hold it against gravity: how far past
// the stop it sags.
double stop_sag(const std::string& step, const std::string& substeps, bool convert) {
  SceneBuilder builder;
  LinkSpec lever = link_at("arm", "lever", at(0, 0, 1.0), kLeverMass);
  lever.com = {kLeverArm, 0, 0};
  lever.inertia = {1e-4, 0, 0, 1e-4, 0, 1e-4};
  Shape bar = box(2 * kLeverArm, 0.02, 0.02);
  bar.pose = at(kLeverArm, 0, 0);
  lever.shapes = {bar};
  const int32_t link = builder.link(lever);
  JointSpec pivot = hinge("arm", "pivot", -1, link, {0, 0, 1.0}, {0, 1, 0}, 0);
  pivot.has_limits = true;
  pivot.lower = -kStopAngle;
  pivot.upper = kStopAngle;
  builder.joint(pivot);
  PhysicsHarness harness({{"step", step},
                          {"substeps", substeps},
                          {"solver", "full"},
                          {"erp", std::to_string(kErp)},
                          {"cfm", std::to_string(kJointCfm)},
                          {"reference_step", convert ? "0.001" : "0"}});
  harness.build(builder.scene());
  harness.step(static_cast<int>(1.0 / harness.dt()));
  double angle = 0;
  harness.joint_state(0, &angle, nullptr, nullptr);
  return std::abs(angle) - kStopAngle;
}

}  // namespace

TEST(StepSoftness, ABallOnASoftContactSinksAsDeepAtTwoMillisecondsAsAtOne) {
  const double expected = kBallMass * 9.81 / stiffness(kErp, kSoftCfm, kReferenceStep);
  EXPECT_NEAR(resting_depth("0.001", true) / expected, 1.0, 0.01);
  EXPECT_NEAR(resting_depth("0.002", true) / expected, 1.0, 0.01);
  EXPECT_NEAR(resting_depth("0.0005", true) / expected, 1.0, 0.01);
  // As given at every step the contact's spring is half as stiff at 2 ms.
  EXPECT_NEAR(resting_depth("0.002", false) / expected, 2.0, 0.02);
  RecordProperty("depth_m", std::to_string(expected));
}

TEST(StepSoftness, ALeverOnItsStopSagsAsFarAtTwoMillisecondsAsAtOne) {
  const double torque = kLeverMass * 9.81 * kLeverArm * std::cos(kStopAngle);
  const double expected = torque / stiffness(kErp, kJointCfm, kReferenceStep);
  EXPECT_NEAR(stop_sag("0.001", "1", true) / expected, 1.0, 0.02);
  EXPECT_NEAR(stop_sag("0.002", "1", true) / expected, 1.0, 0.02);
  EXPECT_NEAR(stop_sag("0.01", "5", true) / expected, 1.0, 0.02) << "2 ms substeps of a tick";
  EXPECT_NEAR(stop_sag("0.002", "1", false) / expected, 2.0, 0.04);
}

TEST(StepSoftness, AtTheReferenceStepTheRunIsTheSameToTheBit) {
  const auto swing = [](Params params) {
    SceneBuilder builder;
    builder.ground(true);
    const int32_t link = add_lever(builder);
    JointSpec pivot = hinge("arm", "pivot", -1, link, {0, 0, 0.14}, {0, 1, 0}, 0);
    pivot.has_limits = true;
    pivot.lower = -0.3;
    pivot.upper = 0.3;
    builder.joint(pivot);
    const int32_t cube = builder.object("cube", box(0.1, 0.1, 0.1), at(0.25, 0, 0.05), 0.2);
    PhysicsHarness harness(params);
    harness.build(builder.scene());
    harness.step(80);
    return std::pair(harness.body_pose(link), harness.body_pose(cube));
  };
  // A 10 ms tick of ten 1 ms steps: 0.01 / 10 is an ulp off 0.001.
  const Params given = {{"step", "0.01"}, {"substeps", "10"}, {"soft_cfm", "1e-4"}};
  const Params converted = {
      {"step", "0.01"}, {"substeps", "10"}, {"soft_cfm", "1e-4"}, {"reference_step", "0.001"}};
  EXPECT_EQ(swing(given), swing(converted));
}

TEST(StepSoftness, BadReferenceStepsAreRefusedNamingTheParameter) {
  for (const char* bad : {"-0.001", "0.5", "nan"})
    expect_configure_refused({{"reference_step", bad}}, {"reference_step", "0.001"});
}

}  // namespace cubsim::test
