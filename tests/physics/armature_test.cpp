// armature: a motor's reflected inertia added about its hinge. A compound pendulum with
// armature a swings with period 2 pi sqrt((m L^2 + I + a) / (m g L)); the pendulum's frame is
// turned about the vertical so that the hinge axis is not the body's own x axis.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "pendulum.hpp"
#include "refusal.hpp"

namespace cubsim::test {
namespace {

using Params = std::initializer_list<std::pair<const std::string, std::string>>;

// The link frame is turned by 60 degrees about z, then swung by the start angle about x (the
// hinge): in body coordinates the hinge axis is (cos 60, -sin 60, 0), and an armature added
// about the world's x axis taken as a body axis would add only a quarter of its inertia.
Pose swung_and_turned_frame() {
  const double turn = std::numbers::pi / 3;
  const double c = std::cos(kPendulumStart / 2), s = std::sin(kPendulumStart / 2);
  const double cz = std::cos(turn / 2), sz = std::sin(turn / 2);
  // (swing about x) * (turn about z)
  const double w = c * cz, x = cz * s, y = -s * sz, z = c * sz;
  const double norm = std::sqrt(x * x + y * y + z * z);
  return at(0, 0, 2.0, 2 * std::acos(w), x / norm, y / norm, z / norm);
}

SceneBuilder turned_pendulum_scene() {
  return pendulum_scene(swung_and_turned_frame());
}

double measured_period(Params params) {
  SceneBuilder builder = turned_pendulum_scene();
  PhysicsHarness harness(params);
  harness.build(builder.scene());
  return period_from(zero_crossings(harness, 8.0), 4);
}

double analytic_period(double armature) {
  return 2 * std::numbers::pi *
         std::sqrt(
             (kPendulumMass * kPendulumLength * kPendulumLength + kPendulumOwnInertia + armature) /
             (kPendulumMass * 9.81 * kPendulumLength));
}

void expect_armature_refused(const std::string& armature, const std::string& naming) {
  expect_configure_refused({{"armature", armature}}, {"armature", naming});
}

}  // namespace

TEST(Armature, SlowsAPendulumAsTheAddedInertiaSays) {
  const double plain = measured_period({});
  EXPECT_NEAR(plain / analytic_period(0), 1.0, 0.01) << plain;
  // As much again as the bob's own inertia about the hinge: sqrt(2) times the period.
  const double geared = measured_period({{"armature", "pendulum/hinge=0.25"}});
  EXPECT_NEAR(geared / analytic_period(0.25), 1.0, 0.01) << geared;
  EXPECT_GT(geared / plain, 1.35);
}

TEST(Armature, TheFirstMatchingRuleApplies) {
  const double first = measured_period({{"armature", "pendulum/hinge=0.25 pendulum/*=2"}});
  EXPECT_NEAR(first / analytic_period(0.25), 1.0, 0.01) << first;
}

TEST(Armature, BadEntriesAreRefusedNamingThem) {
  expect_armature_refused("pendulum/hinge", "'pendulum/hinge' is not PATTERN=VALUE");
  expect_armature_refused("=0.1", "'=0.1' is not PATTERN=VALUE");
  for (const char* value : {"0", "-0.1", "heavy", "0.1kg", "nan", "inf", "11"})
    expect_armature_refused(std::string("pendulum/hinge=") + value,
                            std::string("value '") + value + "'");
  SceneBuilder builder = turned_pendulum_scene();
  expect_build_refused({{"armature", "pendulum/knee=0.1"}}, builder.scene(),
                       {"armature", "pendulum/knee", "matches no moving hinge"});
}

}  // namespace cubsim::test
