#include "scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_paths.hpp"

namespace cubsim::host {
namespace {

using test::data_file;

Eigen::Vector3d vec(const double* v) {
  return {v[0], v[1], v[2]};
}
Eigen::Quaterniond rotation(const double* pose) {
  return {pose[3], pose[4], pose[5], pose[6]};
}

class ArmScene : public ::testing::Test {
 protected:
  WorldSpec world = load_world(data_file("arm.world.xml"));
  Scene scene{world};
  const cubsim_scene& s = scene.c();

  const cubsim_body& body(const char* name) { return s.bodies[scene.find_body(name)]; }
  const cubsim_joint& joint(const char* name) { return s.joints[scene.find_joint(name)]; }
};

TEST_F(ArmScene, HasOneBodyPerLinkAndObject) {
  EXPECT_EQ(s.size, sizeof(cubsim_scene));
  EXPECT_EQ(s.body_count, 4u + 4u + 4u);
  EXPECT_EQ(s.joint_count, 3u + 1u + 3u) << "the fixed-base robot gets world_fixed";
  EXPECT_DOUBLE_EQ(s.step, 0.002);
  EXPECT_EQ(s.ground_plane, 1);
  EXPECT_DOUBLE_EQ(s.gravity[2], -9.8);
  EXPECT_EQ(scene.find_body("nothing"), -1);
  EXPECT_STREQ(body("left/forearm").model, "left");
  EXPECT_STREQ(body("left/forearm").link, "forearm");
}

// Hand computation: robot at (1,2,0) turned 90 degrees about z; shoulder 0.5 up, axis y;
// elbow 0.3 along the upper arm, rolled 90 degrees about x, axis z; tool 0.1 along the forearm.
TEST_F(ArmScene, LinkPosesFollowTheChainOfJointOrigins) {
  EXPECT_TRUE(vec(body("left/base").pose).isApprox(Eigen::Vector3d(1, 2, 0)));
  EXPECT_TRUE(vec(body("left/upper_arm").pose).isApprox(Eigen::Vector3d(1, 2, 0.5)));
  EXPECT_TRUE(vec(body("left/forearm").pose).isApprox(Eigen::Vector3d(1, 2.3, 0.5)));
  EXPECT_TRUE(vec(body("left/tool").pose).isApprox(Eigen::Vector3d(1, 2.4, 0.5)));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(rotation(body("left/forearm").pose).toRotationMatrix().isApprox(expected, 1e-9));
  EXPECT_TRUE(vec(body("right/forearm").pose).isApprox(Eigen::Vector3d(-0.7, 0, 0.5)));
}

TEST_F(ArmScene, JointAnchorsAndAxesAreInTheWorld) {
  const cubsim_joint& shoulder = joint("left/shoulder");
  EXPECT_STREQ(shoulder.joint, "shoulder");
  EXPECT_EQ(shoulder.parent, scene.find_body("left/base"));
  EXPECT_EQ(shoulder.child, scene.find_body("left/upper_arm"));
  EXPECT_TRUE(vec(shoulder.anchor).isApprox(Eigen::Vector3d(1, 2, 0.5)));
  EXPECT_TRUE(vec(shoulder.axis).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-9));
  EXPECT_EQ(shoulder.has_limits, 1);
  EXPECT_DOUBLE_EQ(shoulder.upper, 2.0);
  const cubsim_joint& elbow = joint("left/elbow");
  EXPECT_TRUE(vec(elbow.anchor).isApprox(Eigen::Vector3d(1, 2.3, 0.5)));
  EXPECT_TRUE(vec(elbow.axis).isApprox(Eigen::Vector3d(1, 0, 0), 1e-9));
  EXPECT_NEAR(vec(joint("right/elbow").axis).y(), -1, 1e-9);
  const cubsim_joint& base = joint("left/world_fixed");
  EXPECT_EQ(base.type, CUBSIM_JOINT_FIXED);
  EXPECT_EQ(base.parent, -1);
  EXPECT_EQ(base.child, scene.find_body("left/base"));
  EXPECT_EQ(scene.find_joint("right/world_fixed"), -1) << "base=free";
}

TEST_F(ArmScene, InertiaIsRotatedIntoTheLinkFrame) {
  const cubsim_body& upper = body("left/upper_arm");
  EXPECT_DOUBLE_EQ(upper.mass, 1.0);
  EXPECT_TRUE(vec(upper.com).isApprox(Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_NEAR(upper.inertia[0], 2, 1e-9);
  EXPECT_NEAR(upper.inertia[3], 1, 1e-9);
  EXPECT_NEAR(upper.inertia[5], 3, 1e-9);
  EXPECT_NEAR(upper.inertia[1], 0, 1e-9);
  EXPECT_DOUBLE_EQ(body("left/tool").mass, 0) << "no <inertial>";
}

TEST_F(ArmScene, VisualsCollideOnlyWhenALinkHasNoCollisionGeometry) {
  const cubsim_body& upper = body("left/upper_arm");
  ASSERT_EQ(upper.geom_count, 1u);
  EXPECT_EQ(upper.geoms[0].collides, 1);
  EXPECT_EQ(upper.geoms[0].visible, 1);
  EXPECT_EQ(upper.geoms[0].rgba[2], 1.0f);
  EXPECT_TRUE(vec(upper.geoms[0].pose).isApprox(Eigen::Vector3d(0.15, 0, 0)));
  const cubsim_body& forearm = body("left/forearm");
  ASSERT_EQ(forearm.geom_count, 2u);
  EXPECT_EQ(forearm.geoms[0].collides, 0);
  EXPECT_EQ(forearm.geoms[0].visible, 1);
  EXPECT_EQ(forearm.geoms[1].collides, 1);
  EXPECT_EQ(forearm.geoms[1].visible, 0);
  EXPECT_DOUBLE_EQ(forearm.geoms[1].dims[0], 0.04);
  EXPECT_EQ(body("left/tool").geom_count, 0u);
}

TEST_F(ArmScene, ObjectsHaveSolidInertia) {
  const cubsim_body& box = body("red_box");
  EXPECT_STREQ(box.model, "red_box");
  ASSERT_EQ(box.geom_count, 1u);
  EXPECT_EQ(box.geoms[0].collides, 1);
  EXPECT_EQ(box.geoms[0].visible, 1);
  EXPECT_DOUBLE_EQ(box.geoms[0].mu, 0.5);
  EXPECT_NEAR(box.inertia[0], 0.6 * (0.04 + 0.09) / 12, 1e-12);
  EXPECT_NEAR(box.inertia[3], 0.6 * (0.01 + 0.09) / 12, 1e-12);
  EXPECT_NEAR(box.inertia[5], 0.6 * (0.01 + 0.04) / 12, 1e-12);
  EXPECT_NEAR(body("ball").inertia[0], 0.4 * 0.1 * 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(body("can").inertia[0], 0.2 * (3 * 0.0009 + 0.0144) / 12, 1e-12);
  EXPECT_NEAR(body("can").inertia[5], 0.2 * 0.0009 / 2, 1e-12);
  EXPECT_EQ(body("table").is_static, 1);
  EXPECT_DOUBLE_EQ(body("table").mass, 0);
  EXPECT_TRUE(vec(body("ball").pose).isApprox(Eigen::Vector3d(0.2, 0, 1)));
}

TEST_F(ArmScene, PartsAndSensorsReferToSceneIndices) {
  ASSERT_EQ(s.part_count, 2u);
  const cubsim_part& left = s.parts[0];
  EXPECT_STREQ(left.model, "left");
  EXPECT_STREQ(left.name, "arm");
  ASSERT_EQ(left.motor_count, 2u);
  EXPECT_STREQ(left.motors[1].name, "elbow_roll");
  ASSERT_EQ(left.motors[1].drive_count, 1u);
  EXPECT_EQ(left.motors[1].joints[0], scene.find_joint("left/elbow"));
  EXPECT_EQ(s.parts[1].motors[0].joints[0], scene.find_joint("right/shoulder"));
  EXPECT_DOUBLE_EQ(left.motors[0].lower, -1.5);
  ASSERT_EQ(s.sensor_count, 2u);
  EXPECT_EQ(s.sensors[1].body, scene.find_body("right/forearm"));
  EXPECT_NEAR(s.sensors[1].pose[0], 0.2, 1e-12);
  ASSERT_EQ(s.light_count, 1u);
  EXPECT_EQ(s.lights[0].directional, 1);
}

TEST(Scene, AddsOneLightWhenTheWorldHasNone) {
  WorldSpec empty;
  Scene scene(empty);
  EXPECT_EQ(scene.c().light_count, 1u);
  EXPECT_EQ(scene.c().body_count, 0u);
}

}  // namespace
}  // namespace cubsim::host

namespace cubsim::host {
namespace {

class CompoundScene : public ::testing::Test {
 protected:
  WorldSpec world = load_world(test::data_file("compound.world.xml"));
  Scene scene{world};
  const cubsim_body& body(const char* name) { return scene.c().bodies[scene.find_body(name)]; }
};

TEST_F(CompoundScene, EachGeomKeepsItsPlaceAndColour) {
  const cubsim_body& b = body("dumbbell");
  ASSERT_EQ(b.geom_count, 3u);
  EXPECT_DOUBLE_EQ(b.geoms[0].pose[0], -0.2);
  EXPECT_DOUBLE_EQ(b.geoms[1].pose[0], 0.2);
  EXPECT_FLOAT_EQ(b.geoms[0].rgba[2], 1.0f) << "the object's colour by default";
  EXPECT_FLOAT_EQ(b.geoms[1].rgba[0], 1.0f) << "a geom's own colour wins";
  EXPECT_EQ(b.geoms[2].shape, CUBSIM_SHAPE_CYLINDER);
  for (uint32_t g = 0; g < b.geom_count; ++g) EXPECT_TRUE(b.geoms[g].collides);
}

TEST_F(CompoundScene, MassIsSharedByVolumeAboutTheCommonCentre) {
  const cubsim_body& b = body("dumbbell");
  EXPECT_DOUBLE_EQ(b.mass, 2.0);
  EXPECT_NEAR(b.com[0], 0.0, 1e-12);
  // Analytic: spheres m_s = 2 V_s / V, rod m_r; Ixx = 2 (0.4 m_s r^2) + m_r r_rod^2 / 2 (rod
  // along x); Iyy = Izz = 2 (0.4 m_s r^2 + m_s 0.2^2) + m_r (3 r_rod^2 + L^2) / 12.
  const double vs = 4.0 / 3.0 * M_PI * 1e-3, vr = M_PI * 1e-4 * 0.3, v = 2 * vs + vr;
  const double ms = 2 * vs / v, mr = 2 * vr / v;
  EXPECT_NEAR(b.inertia[0], 2 * 0.4 * ms * 0.01 + mr * 1e-4 / 2, 1e-12);
  const double side = 2 * (0.4 * ms * 0.01 + ms * 0.04) + mr * (3e-4 + 0.09) / 12;
  EXPECT_NEAR(b.inertia[3], side, 1e-12);
  EXPECT_NEAR(b.inertia[5], side, 1e-12);
  EXPECT_NEAR(b.inertia[1], 0.0, 1e-12);
}

TEST_F(CompoundScene, TheCentreOfMassLiesBetweenUnequalParts) {
  const cubsim_body& b = body("lopsided");
  EXPECT_NEAR(b.com[2], 0.15, 1e-12);
  // Two 0.5 kg cubes 0.15 m from the centre: I = 2 (m a^2 / 6 + m d^2) about x and y.
  EXPECT_NEAR(b.inertia[0], 2 * (0.5 * 0.01 / 6 + 0.5 * 0.0225), 1e-12);
  EXPECT_NEAR(b.inertia[5], 2 * 0.5 * 0.01 / 6, 1e-12);
}

}  // namespace
}  // namespace cubsim::host
