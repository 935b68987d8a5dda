// Rolling resistance (rolling_friction = rho, a length): a contact bounds the torque against a
// ball's rolling by rho N. For a solid ball (I = 2/5 m r^2) rolling without slipping the power
// lost is rho m g v / r, so its speed falls at a = 5/7 rho g / r: from speed v it stops after
// d = 7 r v^2 / (10 rho g). On a slope of angle theta it stays put when rho / r > tan(theta),
// else it rolls down at a = 5/7 g (sin(theta) - rho / r cos(theta)). Without it a ball rolls on.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "refusal.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

constexpr double kRadius = 0.03;  // m
constexpr double kRho = 0.002;    // m: rho / r = 0.067
constexpr double kG = 9.81;
constexpr double kPushSpeed = 0.5;  // m/s
constexpr double kPushTime = 0.15;  // s

// A ball at rest on the ground and, behind it along -x, a paddle on a slider that pushes it
// off at kPushSpeed and then stops, so that the ball leaves it and rolls along +x.
struct PushedBall {
  SceneBuilder builder;
  int32_t ball = -1;
  PushedBall() {
    builder.ground(true);
    ball = builder.object("ball", sphere(kRadius), at(0, 0, kRadius), 0.1);
    LinkSpec paddle = link_at("pusher", "paddle", at(-kRadius - 0.015, 0, kRadius), 1.0);
    paddle.shapes = {box(0.02, 0.2, 0.02)};  // clear of the ground: only the ball touches it
    JointSpec slider;
    slider.model = "pusher";
    slider.name = "push";
    slider.type = CUBSIM_JOINT_PRISMATIC;
    slider.child = builder.link(paddle);
    slider.axis = {1, 0, 0};
    slider.effort = 200;
    builder.joint(slider);
  }
};

void command_speed(PhysicsHarness& harness, double speed) {
  JointCommand c;
  c.names = {"push"};
  c.modes = {CUBSIM_JOINT_MODE_VELOCITY};
  c.values = {speed};
  c.ref_speed = {0};
  harness.publish("/pusher/command", c);
}

// Pushes the ball, then lets it leave the paddle and settle into rolling.
void push(PhysicsHarness& harness) {
  command_speed(harness, kPushSpeed);
  harness.step(static_cast<int>(kPushTime / harness.dt()));
  command_speed(harness, 0);
  harness.step(static_cast<int>(0.1 / harness.dt()));
}

// Speed along x from a central difference over +-h (exact under constant acceleration) and the
// position at the middle; steps the harness by 2h.
struct Sample {
  double x = 0, speed = 0;
};
Sample sample(PhysicsHarness& harness, int32_t ball) {
  const int h = 10;
  const double before = harness.body_pose(ball)[0];
  harness.step(h);
  const double middle = harness.body_pose(ball)[0];
  harness.step(h);
  const double after = harness.body_pose(ball)[0];
  return {middle, (after - before) / (2 * h * harness.dt())};
}

// Rotation angle of the ball between two poses (quaternion w at index 3).
double turned(const Pose& a, const Pose& b) {
  const double dot = a[3] * b[3] + a[4] * b[4] + a[5] * b[5] + a[6] * b[6];
  return 2 * std::acos(std::min(1.0, std::abs(dot)));
}

constexpr double kTilt = 2.0 * std::numbers::pi / 180;  // tan = 0.035 < rho / r

// A ball on a static slab tilted by kTilt about y (it rolls towards +x down the slope).
struct BallOnSlope {
  SceneBuilder builder;
  int32_t ball = -1;
  BallOnSlope() {
    builder.object("slope", box(3.0, 1.0, 0.1), at(0, 0, 1.0, kTilt, 0, 1, 0), 0, true);
    const double lift = 0.05 + kRadius;
    ball = builder.object("ball", sphere(kRadius),
                          at(lift * std::sin(kTilt), 0, 1.0 + lift * std::cos(kTilt)), 0.1);
  }
  static double down_slope(const Pose& start, const Pose& now) {
    return (now[0] - start[0]) * std::cos(kTilt) - (now[2] - start[2]) * std::sin(kTilt);
  }
};

}  // namespace

TEST(Rolling, APushedBallStopsAfterTheAnalyticDistance) {
  PushedBall scene;
  PhysicsHarness harness({{"rolling_friction", std::to_string(kRho)}});
  harness.build(scene.builder.scene());
  push(harness);
  const Pose start_pose = harness.body_pose(scene.ball);
  const Sample start = sample(harness, scene.ball);
  ASSERT_GT(start.speed, 0.3) << "the paddle did not launch the ball";
  // It rolls rather than slides: its centre moved r times the angle it turned.
  const Pose later = harness.body_pose(scene.ball);
  EXPECT_NEAR(turned(start_pose, later) * kRadius / (later[0] - start_pose[0]), 1.0, 0.02);
  double last = start.x;
  int still = 0;
  for (int i = 0; i < 5000 && still < 100; ++i) {
    harness.step();
    const double x = harness.body_pose(scene.ball)[0];
    still = std::abs(x - last) < 1e-7 ? still + 1 : 0;
    last = x;
  }
  ASSERT_GE(still, 100) << "the ball did not stop within 5 s";
  const double expected = 7 * kRadius * start.speed * start.speed / (10 * kRho * kG);
  const double travelled = last - start.x;
  EXPECT_NEAR(travelled / expected, 1.0, 0.03)
      << "rolled " << travelled << " m from " << start.speed << " m/s, expected " << expected;
  RecordProperty("stopping_distance_ratio", std::to_string(travelled / expected));
}

TEST(Rolling, WithoutRollingResistanceAPushedBallRollsOn) {
  PushedBall scene;
  PhysicsHarness harness;
  harness.build(scene.builder.scene());
  push(harness);
  const Sample start = sample(harness, scene.ball);
  harness.step(2000);
  const Sample end = sample(harness, scene.ball);
  ASSERT_GT(start.speed, 0.3);
  EXPECT_GT(end.speed / start.speed, 0.99) << "from " << start.speed << " to " << end.speed;
}

TEST(Rolling, ABallStaysOnASlopeGentlerThanRhoOverR) {
  BallOnSlope slope;
  PhysicsHarness harness({{"rolling_friction", std::to_string(kRho)}});
  harness.build(slope.builder.scene());
  harness.step(100);
  const Pose settled = harness.body_pose(slope.ball);
  harness.step(2000);
  const double rolled = BallOnSlope::down_slope(settled, harness.body_pose(slope.ball));
  EXPECT_LT(std::abs(rolled), 1e-3) << "rolled " << rolled << " m in 2 s";
}

TEST(Rolling, RollingDownASteeperSlopeIsSlowedByRhoOverR) {
  // rho / r = 0.017 < tan 2 deg: it rolls, at 5/7 g (sin - rho / r cos).
  const double rho = 0.0005;
  BallOnSlope slope;
  PhysicsHarness harness({{"rolling_friction", std::to_string(rho)}});
  harness.build(slope.builder.scene());
  harness.step(100);
  const double measured =
      measured_travel(harness, slope.ball, 500, BallOnSlope::down_slope).acceleration;
  const double expected = 5.0 / 7.0 * kG * (std::sin(kTilt) - rho / kRadius * std::cos(kTilt));
  EXPECT_NEAR(measured / expected, 1.0, 0.03) << "a = " << measured << ", expected " << expected;
}

TEST(Rolling, BadCoefficientsAreRefusedByName) {
  for (const char* name : {"rolling_friction", "spinning_friction"})
    expect_configure_refused({{name, "-0.1"}}, {name});
}

}  // namespace cubsim::test
