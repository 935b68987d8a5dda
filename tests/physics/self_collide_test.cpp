// The self_collide parameter: links of one robot named in its two lists collide with each
// other (a hand against the torso); other pairs of the robot, and joined links, do not.
#include <gtest/gtest.h>

#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

// A torso fixed to the world and an arm hinged to it (the shoulder), whose hand box, fixed to
// the arm (the wrist), hangs 5 cm in front of the torso's face: hand and torso are not joined.
struct Robot {
  SceneBuilder builder;
  int32_t torso = -1, arm = -1, hand = -1;
};

Robot torso_and_arm() {
  Robot r;
  LinkSpec torso = link_at("bot", "torso", at(0, 0, 1), 5);
  torso.shapes = {box(0.1, 0.3, 0.4)};
  r.torso = r.builder.link(torso);
  r.builder.joint(fixed_joint("bot", "world_fixed", -1, r.torso, {0, 0, 1}));

  LinkSpec arm = link_at("bot", "arm", at(0.10, 0, 1), 0.2);
  arm.com = {0, 0, -0.1};
  r.arm = r.builder.link(arm);
  r.builder.joint(hinge("bot", "shoulder", r.torso, r.arm, {0.10, 0, 1}, {0, 1, 0}, 20));

  LinkSpec hand = link_at("bot", "hand", at(0.10, 0, 0.8), 0.5);
  hand.shapes = {box(0.04, 0.08, 0.1)};
  r.hand = r.builder.link(hand);
  r.builder.joint(fixed_joint("bot", "wrist", r.arm, r.hand, {0.10, 0, 0.8}));
  return r;
}

// Swings the hand backwards into the torso for 1 s; returns the hand's x at the end.
double swing_into_torso(PhysicsHarness& harness, const Robot& robot) {
  JointCommand c;
  c.names = {"shoulder"};
  c.modes = {CUBSIM_JOINT_MODE_VELOCITY};
  c.values = {1.0};  // rad/s about +y: the hanging hand moves towards -x
  c.ref_speed = {0};
  harness.publish("/bot/command", c);
  harness.step(1000);
  return harness.body_pose(robot.hand)[0];
}

}  // namespace

TEST(SelfCollide, TheNamedPairCollidesAndNothingElse) {
  Robot free_robot = torso_and_arm();
  PhysicsHarness plain;
  plain.build(free_robot.builder.scene());
  // Without it the hand passes through the torso (its face is at x = 0.05).
  EXPECT_LT(swing_into_torso(plain, free_robot), 0.0);

  Robot robot = torso_and_arm();
  // The arm lists no shapes, the torso is joined only to the arm: one pair can touch.
  PhysicsHarness touching({{"self_collide", "bot/hand bot/arm | bot/torso"}});
  touching.build(robot.builder.scene());
  // The palm's back face (2 cm behind its centre) stops at the torso's face.
  EXPECT_NEAR(swing_into_torso(touching, robot), 0.05 + 0.02, 0.01);
}

TEST(SelfCollide, AMalformedValueIsRefused) {
  Robot robot = torso_and_arm();
  for (const char* value : {"bot/hand", "bot/hand | bot/torso | bot/hand", "| bot/torso"}) {
    PhysicsHarness harness({{"self_collide", value}});
    try {
      harness.build(robot.builder.scene());
      ADD_FAILURE() << "accepted self_collide=\"" << value << "\"";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("self_collide"), std::string::npos) << e.what();
    }
  }
}

}  // namespace cubsim::test
