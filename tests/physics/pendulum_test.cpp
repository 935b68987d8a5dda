// A point-like mass on a light rod: small-angle period 2 pi sqrt(L / g), measured from the
// zero crossings of the hinge angle published on /pendulum/state.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

constexpr double kLength = 0.5;
constexpr double kStart = 0.05;  // rad: the amplitude correction (1 + a^2/16) is 0.016 %

// The arm's frame sits at the hinge, swung by kStart about x; the bob is kLength below it.
void add_pendulum(SceneBuilder& builder) {
  LinkSpec arm;
  arm.model = "pendulum";
  arm.link = "arm";
  arm.pose = at(0, 0, 2.0, kStart, 1, 0, 0);
  arm.mass = 1.0;
  arm.com = {0, 0, -kLength};
  arm.inertia = {3.6e-4, 0, 0, 3.6e-4, 0, 3.6e-4};
  Shape bob = sphere(0.01);
  bob.pose = at(0, 0, -kLength);
  arm.shapes = {bob};
  const int32_t body = builder.link(arm);
  JointSpec hinge;
  hinge.model = "pendulum";
  hinge.name = "hinge";
  hinge.child = body;
  hinge.anchor = {0, 0, 2.0};
  hinge.axis = {1, 0, 0};
  hinge.initial_position = kStart;
  builder.joint(hinge);
}

double hinge_angle(const PhysicsHarness& harness) {
  const auto state = harness.latest<JointState>("/pendulum/state");
  EXPECT_TRUE(state.has_value());
  EXPECT_EQ(state->names, std::vector<std::string>{"hinge"});
  return state->position.at(0);
}

}  // namespace

TEST(Pendulum, SmallAnglePeriodWithinOnePercent) {
  SceneBuilder builder;
  add_pendulum(builder);
  PhysicsHarness harness;
  harness.build(builder.scene());
  EXPECT_NEAR(hinge_angle(harness), kStart, 1e-12);  // the scene's initial position

  std::vector<double> crossings;
  double previous = hinge_angle(harness);
  while (harness.time() < 8.0) {
    harness.step();
    const double angle = hinge_angle(harness);
    if ((previous > 0) != (angle > 0))  // interpolate the crossing inside the step
      crossings.push_back(harness.time() - harness.dt() * angle / (angle - previous));
    previous = angle;
  }
  ASSERT_GE(crossings.size(), 8u);
  const double period =
      2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double expected = 2 * std::numbers::pi * std::sqrt(kLength / 9.81);
  EXPECT_NEAR(period / expected, 1.0, 0.01) << "period " << period << " s, expected " << expected;
  RecordProperty("period_s", std::to_string(period));
}

}  // namespace cubsim::test
