// A point-like mass on a light rod: small-angle period 2 pi sqrt(L / g), measured from the
// zero crossings of the hinge angle published on /pendulum/state.
#include "pendulum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cubsim::test {

TEST(Pendulum, SmallAnglePeriodWithinOnePercent) {
  // The arm's frame sits at the hinge, swung by the start angle about x.
  SceneBuilder builder = pendulum_scene(at(0, 0, 2.0, kPendulumStart, 1, 0, 0));
  PhysicsHarness harness;
  harness.build(builder.scene());
  const auto state = harness.latest<JointState>("/pendulum/state");
  ASSERT_TRUE(state.has_value());
  EXPECT_EQ(state->names, std::vector<std::string>{"hinge"});
  EXPECT_NEAR(pendulum_angle(harness), kPendulumStart, 1e-12);  // the scene's initial position

  const std::vector<double> crossings = zero_crossings(harness, 8.0);
  ASSERT_GE(crossings.size(), 8u);
  const double period = period_from(crossings, 8);
  // A point-like bob: the own inertia changes the period by 0.07 %.
  const double expected = 2 * std::numbers::pi * std::sqrt(kPendulumLength / 9.81);
  EXPECT_NEAR(period / expected, 1.0, 0.01) << "period " << period << " s, expected " << expected;
  RecordProperty("period_s", std::to_string(period));
}

}  // namespace cubsim::test
