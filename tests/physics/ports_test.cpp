// What the backend publishes and reports: poses, contacts, touch forces, metrics, and that
// every documented parameter is read.
#include <gtest/gtest.h>

#include <algorithm>

#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

// A robot hand link (with a touch sensor) lying on the ground, and a falling named ball.
struct Scene {
  SceneBuilder builder;
  int32_t palm = -1, ball = -1;
  Scene() {
    builder.ground(true);
    LinkSpec hand{"icub",
                  "palm",
                  at(0, 0, 0.05),
                  0.4,
                  {0, 0, 0},
                  {1e-3, 0, 0, 1e-3, 0, 1e-3},
                  {box(0.1, 0.1, 0.1)}};
    palm = builder.link(hand);
    builder.touch_sensor("icub", "palm_touch", palm);
    ball = builder.object("blue_ball", sphere(0.05), at(1, 0, 0.5), 0.1);
  }
};

}  // namespace

TEST(Ports, PosesNameEveryBodyAndFollowTheBodies) {
  Scene s;
  PhysicsHarness harness;
  harness.build(s.builder.scene());
  harness.step(10);
  const auto poses = harness.latest<Poses>("/physics/poses").value();
  EXPECT_EQ(poses.names, (std::vector<std::string>{"icub/palm", "blue_ball"}));
  ASSERT_EQ(poses.poses.size(), 14u);
  EXPECT_EQ(poses.poses[7 + 2], harness.body_pose(s.ball)[2]);
}

TEST(Ports, TouchReportsTheNormalForceOnTheSensorsBody) {
  Scene s;
  PhysicsHarness harness;
  harness.build(s.builder.scene());
  harness.step(500);
  const auto touch = harness.latest<Vector>("/icub/touch").value();
  EXPECT_EQ(touch.names, std::vector<std::string>{"palm_touch"});
  EXPECT_NEAR(touch.values.at(0), 0.4 * 9.81, 0.02 * 0.4 * 9.81);
}

TEST(Ports, ContactsNameBothBodiesWithTheGroundUnnamed) {
  Scene s;
  PhysicsHarness harness;
  harness.build(s.builder.scene());
  harness.step(500);
  const auto contacts = harness.latest<Contacts>("/physics/contacts").value().contacts;
  ASSERT_FALSE(contacts.empty());
  double total = 0;
  for (const Contact& c : contacts) {
    EXPECT_TRUE(c.body_a == "icub/palm" || c.body_a == "blue_ball") << c.body_a;
    EXPECT_EQ(c.body_b, "");
    EXPECT_LT(c.normal[2], -0.99);  // from the body down into the ground
    if (c.body_a == "icub/palm") total += c.normal_force;
  }
  EXPECT_NEAR(total, 0.4 * 9.81, 0.02 * 0.4 * 9.81);
}

TEST(Ports, MetricsAtStop) {
  Scene s;
  PhysicsHarness harness;
  harness.build(s.builder.scene());
  harness.step(1000);
  harness.stop();
  const auto& r = harness.reports();
  EXPECT_EQ(r.at("steps"), "1000");
  EXPECT_GT(std::stod(r.at("mean_contacts_per_step")), 4.0);  // the palm's four corners
  EXPECT_GT(std::stod(r.at("step_time_s")), 0.0);
  EXPECT_GT(std::stod(r.at("collide_time_s")), 0.0);
  // Only named objects, not robot links; the ball rests on the ground at its radius.
  const std::string& positions = r.at("final_positions");
  EXPECT_EQ(positions.find("palm"), std::string::npos) << positions;
  EXPECT_EQ(positions.rfind("{\"blue_ball\":[1.0", 0), 0u) << positions;
}

TEST(Ports, EveryDocumentedParameterIsRead) {
  PhysicsHarness harness({{"step", "0.002"},
                          {"substeps", "2"},
                          {"solver", "full"},
                          {"iterations", "20"},
                          {"erp", "0.5"},
                          {"cfm", "1e-6"},
                          {"mu", "0.4"},
                          {"bounce", "0.2"},
                          {"surface_layer", "0.0005"},
                          {"soft_cfm", "1e-4"},
                          {"rolling_friction", "0.002"},
                          {"spinning_friction", "0.001"},
                          {"auto_disable", "true"},
                          {"auto_disable_linear", "0.01"},
                          {"auto_disable_angular", "0.1"},
                          {"auto_disable_time", "0.5"},
                          {"max_contacts", "4"},
                          {"max_speed", "50"},
                          {"position_gains", "10 0.5 0.01"},
                          {"self_collision", "true"},
                          {"initial_mode", "position"}});
  harness.configure();
  EXPECT_TRUE(harness.unread_params().empty());
}

TEST(Ports, HoldInitialModeKeepsJointsWhereTheyStart) {
  SceneBuilder builder;
  LinkSpec arm{"arm", "forearm", at(0, 0, 1), 1.0, {0, 0.25, 0}, {1e-3, 0, 0, 1e-3, 0, 1e-3}, {}};
  const int32_t body = builder.link(arm);
  builder.joint({"arm",
                 "elbow",
                 CUBSIM_JOINT_REVOLUTE,
                 -1,
                 body,
                 {0, 0, 1},
                 {1, 0, 0},
                 false,
                 0,
                 0,
                 10,
                 0,
                 0.2});
  PhysicsHarness harness({{"initial_mode", "position"}});
  harness.build(builder.scene());
  harness.step(2000);
  EXPECT_NEAR(harness.latest<JointState>("/arm/state")->position.at(0), 0.2, 0.005);
}

}  // namespace cubsim::test
