// Contacts: a box resting on the ground stays put; a box on an incline sticks when
// mu > tan(theta) and otherwise slides with acceleration g (sin(theta) - mu cos(theta)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

double distance(const Pose& a, const Pose& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

constexpr double kTilt = std::numbers::pi / 6;  // 30 degrees: tan = 0.577

// A static slab tilted by kTilt about y and a 10 cm cube resting on it, both with friction mu.
struct Incline {
  SceneBuilder builder;
  int32_t cube = -1;
  explicit Incline(double mu) {
    Shape slab = box(3.0, 1.0, 0.1);
    slab.mu = mu;
    builder.object("incline", slab, at(0, 0, 1.0, kTilt, 0, 1, 0), 0, true);
    Shape block = box(0.1, 0.1, 0.1);
    block.mu = mu;
    // On the slab's upper face: its normal is (sin, 0, cos) for a tilt about y.
    const double lift = 0.05 + 0.05;
    cube = builder.object(
        "cube", block, at(lift * std::sin(kTilt), 0, 1.0 + lift * std::cos(kTilt), kTilt, 0, 1, 0),
        0.5);
  }
  // Distance travelled down the slope, along (cos, 0, -sin) for this tilt.
  static double down_slope(const Pose& start, const Pose& now) {
    const double dx = now[0] - start[0], dz = now[2] - start[2];
    return dx * std::cos(kTilt) - dz * std::sin(kTilt);
  }
};

}  // namespace

TEST(Contact, BoxRestingOnTheGroundDriftsLessThanOneMillimetreInTenSeconds) {
  SceneBuilder builder;
  builder.ground(true);
  const int32_t cube = builder.object("cube", box(0.2, 0.2, 0.2), at(0.5, 0.5, 0.1), 1.0);
  PhysicsHarness harness;
  harness.build(builder.scene());
  const Pose start = harness.body_pose(cube);
  harness.step(10000);
  const Pose end = harness.body_pose(cube);
  EXPECT_LT(distance(start, end), 1e-3) << "drift " << distance(start, end) << " m";
  RecordProperty("drift_m", std::to_string(distance(start, end)));
}

TEST(Contact, BoxOnInclineSticksWhenMuExceedsTangent) {
  Incline incline(0.8);
  PhysicsHarness harness;
  harness.build(incline.builder.scene());
  harness.step(100);  // settle onto the slab
  const Pose settled = harness.body_pose(incline.cube);
  harness.step(2000);
  const double slid = Incline::down_slope(settled, harness.body_pose(incline.cube));
  EXPECT_LT(std::abs(slid), 1e-3) << "slid " << slid << " m in 2 s";
}

// Boxes do not roll: rolling resistance on leaves their sliding as it was.
class CoulombSliding : public testing::TestWithParam<const char*> {};

TEST_P(CoulombSliding, BoxOnInclineSlidesWithCoulombAcceleration) {
  const double mu = 0.3;
  Incline incline(mu);
  PhysicsHarness harness({{"rolling_friction", GetParam()}});
  harness.build(incline.builder.scene());
  harness.step(100);
  const Travel travel = measured_travel(harness, incline.cube, 500, Incline::down_slope);
  const double measured = travel.acceleration;
  const double expected = 9.81 * (std::sin(kTilt) - mu * std::cos(kTilt));
  EXPECT_GT(travel.distance, 0.1);
  EXPECT_NEAR(measured / expected, 1.0, 0.03) << "a = " << measured << ", expected " << expected;
}

INSTANTIATE_TEST_SUITE_P(Contact, CoulombSliding, testing::Values("0", "0.002"));

TEST(Contact, ObjectsLandOnATableAndTheGround) {
  SceneBuilder builder;
  builder.ground(true);
  builder.object("table", box(1.0, 1.0, 0.1), at(0, 0, 0.5), 0, true);
  const int32_t ball = builder.object("ball", sphere(0.05), at(0.2, 0, 1.0), 0.1);
  const int32_t can = builder.object("can", cylinder(0.03, 0.1), at(-0.2, 0, 1.0), 0.1);
  const int32_t cube = builder.object("cube", box(0.1, 0.1, 0.1), at(0.8, 0, 1.0), 0.1);
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.step(2000);
  EXPECT_NEAR(harness.body_pose(ball)[2], 0.55 + 0.05, 3e-3);
  EXPECT_NEAR(harness.body_pose(can)[2], 0.55 + 0.05, 3e-3);
  EXPECT_NEAR(harness.body_pose(cube)[2], 0.05, 3e-3);
}

TEST(Contact, BounceMakesASphereReboundAndRestitutionZeroDoesNot) {
  for (const double bounce : {0.0, 0.8}) {
    SceneBuilder builder;
    builder.ground(true);
    Shape ball = sphere(0.05);
    ball.bounce = bounce;
    const int32_t body = builder.object("ball", ball, at(0, 0, 1.0), 0.1);
    PhysicsHarness harness;
    harness.build(builder.scene());
    double highest_after_impact = 0;
    bool landed = false;
    for (int i = 0; i < 1500; ++i) {
      harness.step();
      const double z = harness.body_pose(body)[2];
      landed = landed || z < 0.06;
      if (landed) highest_after_impact = std::max(highest_after_impact, z);
    }
    ASSERT_TRUE(landed);
    if (bounce == 0.0)
      EXPECT_LT(highest_after_impact, 0.06);
    else  // restitution e returns to about e^2 of the drop height
      EXPECT_NEAR(highest_after_impact - 0.05, 0.64 * 0.95, 0.08);
  }
}

}  // namespace cubsim::test
