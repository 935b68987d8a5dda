#include <cubsim/cubsim.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "robot_model.hpp"
#include "test_paths.hpp"

namespace cubsim::host {
namespace {

using test::data_file;

Eigen::Matrix3d explicit_rpy(double roll, double pitch, double yaw) {
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll);
  ry << std::cos(pitch), 0, std::sin(pitch), 0, 1, 0, -std::sin(pitch), 0, std::cos(pitch);
  rz << std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1;
  return rz * ry * rx;
}

TEST(RotationFromRpy, IsFixedAxisRollPitchYaw) {
  const Eigen::Matrix3d expected = explicit_rpy(0.1, 0.2, 0.3);
  const Eigen::Matrix3d actual = rotation_from_rpy({0.1, 0.2, 0.3}).toRotationMatrix();
  EXPECT_TRUE(actual.isApprox(expected, 1e-12)) << actual << "\nvs\n" << expected;
}

TEST(LoadUrdf, ReadsLinksJointsAndLimits) {
  const RobotModel arm = load_urdf(data_file("two_link_arm.urdf"));
  EXPECT_EQ(arm.name, "arm");
  ASSERT_EQ(arm.links.size(), 4u);
  ASSERT_EQ(arm.joints.size(), 3u);
  EXPECT_EQ(arm.root_link, "base");
  EXPECT_DOUBLE_EQ(arm.total_mass(), 3.5);

  const Joint& shoulder = *arm.find_joint("shoulder");
  EXPECT_EQ(shoulder.type, CUBSIM_JOINT_REVOLUTE);
  EXPECT_TRUE(shoulder.has_limits);
  EXPECT_DOUBLE_EQ(shoulder.lower, -1.5);
  EXPECT_DOUBLE_EQ(shoulder.upper, 2.0);
  EXPECT_DOUBLE_EQ(shoulder.effort, 20);
  EXPECT_DOUBLE_EQ(shoulder.velocity, 3);
  EXPECT_DOUBLE_EQ(shoulder.damping, 0.1);
  EXPECT_DOUBLE_EQ(shoulder.friction, 0.05);

  const Joint& elbow = *arm.find_joint("elbow");
  EXPECT_EQ(elbow.type, CUBSIM_JOINT_CONTINUOUS);
  EXPECT_FALSE(elbow.has_limits);
  EXPECT_TRUE(elbow.axis.isApprox(Eigen::Vector3d::UnitZ())) << "axis is normalised";
  EXPECT_EQ(arm.find_joint("tool_mount")->type, CUBSIM_JOINT_FIXED);
  EXPECT_EQ(arm.find_link("tool")->inertial, std::nullopt);
}

TEST(LoadUrdf, ReadsGeometryAndMaterialsDefinedAfterUse) {
  const RobotModel arm = load_urdf(data_file("two_link_arm.urdf"));
  const Link& upper = *arm.find_link("upper_arm");
  ASSERT_EQ(upper.visuals.size(), 1u);
  EXPECT_EQ(upper.visuals[0].geometry.shape, CUBSIM_SHAPE_CYLINDER);
  EXPECT_DOUBLE_EQ(upper.visuals[0].geometry.dims[0], 0.03);
  EXPECT_DOUBLE_EQ(upper.visuals[0].geometry.dims[1], 0.3);
  EXPECT_EQ(upper.visuals[0].rgba, (std::array<float, 4>{0, 0, 1, 1}));
  EXPECT_TRUE(upper.visuals[0].origin.position.isApprox(Eigen::Vector3d(0.15, 0, 0)));
  const Link& base = *arm.find_link("base");
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].geometry.dims, (std::array<double, 3>{0.2, 0.2, 0.1}));
}

TEST(LoadUrdf, LoadsTutorialStyleRobotSkippingExtensions) {
  const RobotModel robot = load_urdf(data_file("r2d2_style.urdf"));
  EXPECT_EQ(robot.name, "visual");
  EXPECT_EQ(robot.links.size(), 4u);
  EXPECT_EQ(robot.joints.size(), 3u);
  EXPECT_EQ(robot.controllable_joint_count(), 2);
  EXPECT_TRUE(robot.parts.empty());
  EXPECT_EQ(robot.find_link("base_link")->visuals[0].rgba, (std::array<float, 4>{0, 0, 0.8f, 1}));
  const Joint& gripper = *robot.find_joint("gripper_extension");
  EXPECT_EQ(gripper.type, CUBSIM_JOINT_PRISMATIC);
  EXPECT_DOUBLE_EQ(gripper.lower, -0.38);
  EXPECT_DOUBLE_EQ(gripper.upper, 0);
  EXPECT_TRUE(gripper.axis.isApprox(Eigen::Vector3d::UnitX())) << "URDF's default axis";
}

TEST(LoadUrdf, ResolvesPackageUrisUpwardAndKeepsLostMeshesWithAWarning) {
  const RobotModel robot = load_urdf(data_file("r2d2_style.urdf"));
  const Link& pole = *robot.find_link("gripper_pole");
  ASSERT_EQ(pole.visuals.size(), 2u);
  const Geometry& found = pole.visuals[0].geometry;
  EXPECT_EQ(found.shape, CUBSIM_SHAPE_MESH);
  EXPECT_EQ(std::filesystem::path(found.mesh_uri),
            data_file("arm_description/meshes/hand.stl").lexically_normal());
  EXPECT_EQ(found.dims, (std::array<double, 3>{0.1, 0.1, 0.1}));
  EXPECT_EQ(pole.visuals[0].rgba, (std::array<float, 4>{0.5f, 0.5f, 0.5f, 1}));
  EXPECT_EQ(pole.visuals[1].geometry.mesh_uri, "package://not_installed/meshes/l_finger.dae");
  ASSERT_EQ(robot.warnings.size(), 1u);
  EXPECT_NE(robot.warnings[0].find("r2d2_style.urdf:"), std::string::npos);
}

TEST(LoadUrdf, ResolvesPackageUrisThroughRosPackagePath) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "cubsim_ros_path";
  std::filesystem::create_directories(root / "not_installed" / "meshes");
  std::ofstream(root / "not_installed" / "meshes" / "l_finger.dae") << "<COLLADA/>";
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + root.string()).c_str(), 1);
  const RobotModel robot = load_urdf(data_file("r2d2_style.urdf"));
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(robot.find_link("gripper_pole")->visuals[1].geometry.mesh_uri,
            (root / "not_installed" / "meshes" / "l_finger.dae").string());
  EXPECT_TRUE(robot.warnings.empty());
  std::filesystem::remove_all(root);
}

TEST(LoadUrdf, MissingFileNamesTheFile) {
  try {
    load_urdf(data_file("no_such_robot.urdf"));
    FAIL() << "expected a LoadError";
  } catch (const LoadError& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_robot.urdf: URDF not found"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace cubsim::host
