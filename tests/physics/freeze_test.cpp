// The freeze parameter: links of joints that never move become static geometry. A robot fixed
// to the world (base, a leg hanging from it, an arm held against gravity) is simulated with
// and without its base and leg frozen; the arm must behave the same and the leg stay put.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "refusal.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

struct Robot {
  SceneBuilder builder;
  int32_t base = -1, leg = -1, arm = -1;
};

Robot fixed_base_robot() {
  Robot r;
  LinkSpec base = link_at("bot", "base", at(0, 0, 1), 5);
  base.shapes = {box(0.2, 0.2, 0.1)};
  r.base = r.builder.link(base);
  r.builder.joint(fixed_joint("bot", "world_fixed", -1, r.base, {0, 0, 1}));

  LinkSpec leg = link_at("bot", "leg", at(0, 0, 0.95), 1.5);
  leg.com = {0, 0, -0.2};
  Shape shin = cylinder(0.03, 0.3);
  shin.pose = at(0, 0, -0.2);
  leg.shapes = {shin};
  r.leg = r.builder.link(leg);
  JointSpec hip = hinge("bot", "hip", r.base, r.leg, {0, 0, 0.95}, {0, 1, 0}, 50);
  hip.initial_position = 0.3;  // the leg swung forward: gravity pulls it back
  r.builder.joint(hip);

  LinkSpec arm = link_at("bot", "arm", at(0, 0.1, 1.05), 1);
  arm.com = {0, 0.25, 0};
  Shape hand = sphere(0.03);
  hand.pose = at(0, 0.25, 0);
  arm.shapes = {hand};
  r.arm = r.builder.link(arm);
  r.builder.joint(hinge("bot", "shoulder", r.base, r.arm, {0, 0.1, 1.05}, {1, 0, 0}, 10));
  return r;
}

JointCommand hold(double hip, double shoulder) {
  JointCommand c;
  c.names = {"hip", "shoulder"};
  c.modes = {CUBSIM_JOINT_MODE_POSITION, CUBSIM_JOINT_MODE_POSITION};
  c.values = {hip, shoulder};
  c.ref_speed = {0, 0};
  return c;
}

// Shoulder angle over 2 s of a move to 0.4 rad, sampled every 10 ms.
std::vector<double> shoulder_trajectory(PhysicsHarness& harness) {
  harness.publish("/bot/command", hold(0.3, 0.4));
  std::vector<double> q;
  for (int i = 0; i < 200; ++i) {
    harness.step(10);
    q.push_back(harness.latest<JointState>("/bot/state")->position[1]);
  }
  return q;
}

}  // namespace

TEST(Freeze, FrozenLinksStayPutAndTheRestMovesAsWithoutIt) {
  Robot plain = fixed_base_robot();
  PhysicsHarness reference({{"initial_mode", "position"}});
  reference.build(plain.builder.scene());
  const std::vector<double> expected = shoulder_trajectory(reference);

  Robot robot = fixed_base_robot();
  PhysicsHarness frozen({{"initial_mode", "position"}, {"freeze", "bot/world_fixed bot/hip"}});
  frozen.build(robot.builder.scene());
  const Pose leg_before = frozen.body_pose(robot.leg);
  const std::vector<double> got = shoulder_trajectory(frozen);

  double worst = 0;
  for (size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::abs(got[i] - expected[i]));
  // Measured 0.07 deg: without the freeze the base yields a little on its fixed joint.
  EXPECT_LT(worst, 0.1 * kDegree) << "the arm moves differently with the base and leg frozen";
  EXPECT_NEAR(got.back(), 0.4, 0.5 * kDegree);
  const Pose leg_after = frozen.body_pose(robot.leg);
  for (int k = 0; k < CUBSIM_POSE_SIZE; ++k) EXPECT_EQ(leg_after[k], leg_before[k]) << k;
  const JointState s = frozen.latest<JointState>("/bot/state").value();
  ASSERT_EQ(s.names[0], "hip");
  EXPECT_EQ(s.position[0], 0.3);
  EXPECT_EQ(s.velocity[0], 0);
  EXPECT_TRUE(frozen.log().empty()) << frozen.log().front();
}

TEST(Freeze, ACommandThatWouldMoveAFrozenJointWarnsOnce) {
  Robot robot = fixed_base_robot();
  PhysicsHarness harness({{"freeze", "bot/*"}});
  harness.build(robot.builder.scene());
  for (int i = 0; i < 3; ++i) {
    harness.publish("/bot/command", hold(0.8, 0.0));
    harness.step(5);
  }
  // The hip is asked to move (0.3 -> 0.8 rad), the shoulder to stay where it is frozen.
  ASSERT_EQ(harness.log().size(), 1u);
  EXPECT_NE(harness.log()[0].find("'bot/hip' is frozen"), std::string::npos) << harness.log()[0];
  EXPECT_EQ(harness.latest<JointState>("/bot/state")->position[0], 0.3);
}

TEST(Freeze, BadPatternsAreRefusedWithTheirName) {
  {
    Robot robot = fixed_base_robot();
    expect_build_refused({{"freeze", "bot/knee"}}, robot.builder.scene(),
                         {"'bot/knee' matches no joint"});
  }
  Robot robot = fixed_base_robot();  // the hip's parent, the base, still moves
  expect_build_refused({{"freeze", "bot/hip"}}, robot.builder.scene(),
                       {"'bot/hip' cannot be frozen"});
}

}  // namespace cubsim::test
