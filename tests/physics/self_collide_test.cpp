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
  LinkSpec torso;
  torso.model = "bot";
  torso.link = "torso";
  torso.pose = at(0, 0, 1);
  torso.mass = 5;
  torso.shapes = {box(0.1, 0.3, 0.4)};
  r.torso = r.builder.link(torso);
  JointSpec fixed;
  fixed.model = "bot";
  fixed.name = "world_fixed";
  fixed.type = CUBSIM_JOINT_FIXED;
  fixed.child = r.torso;
  fixed.anchor = {0, 0, 1};
  r.builder.joint(fixed);

  LinkSpec arm;
  arm.model = "bot";
  arm.link = "arm";
  arm.pose = at(0.10, 0, 1);
  arm.mass = 0.2;
  arm.com = {0, 0, -0.1};
  r.arm = r.builder.link(arm);
  JointSpec shoulder;
  shoulder.model = "bot";
  shoulder.name = "shoulder";
  shoulder.parent = r.torso;
  shoulder.child = r.arm;
  shoulder.anchor = {0.10, 0, 1};
  shoulder.axis = {0, 1, 0};
  shoulder.effort = 20;
  r.builder.joint(shoulder);

  LinkSpec hand;
  hand.model = "bot";
  hand.link = "hand";
  hand.pose = at(0.10, 0, 0.8);
  hand.mass = 0.5;
  hand.shapes = {box(0.04, 0.08, 0.1)};
  r.hand = r.builder.link(hand);
  JointSpec wrist;
  wrist.model = "bot";
  wrist.name = "wrist";
  wrist.type = CUBSIM_JOINT_FIXED;
  wrist.parent = r.arm;
  wrist.child = r.hand;
  wrist.anchor = {0.10, 0, 0.8};
  r.builder.joint(wrist);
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
