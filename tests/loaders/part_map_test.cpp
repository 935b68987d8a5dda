#include <gtest/gtest.h>

#include <cmath>

#include "robot_model.hpp"
#include "test_paths.hpp"

namespace cubsim::host {
namespace {

using test::data_file;

TEST(PartMap, IsLoadedBesideTheUrdf) {
  const RobotModel arm = load_urdf(data_file("two_link_arm.urdf"));
  EXPECT_EQ(arm.part_map_file, data_file("two_link_arm.parts.xml"));
  ASSERT_EQ(arm.parts.size(), 1u);
  const Part& part = arm.parts[0];
  EXPECT_EQ(part.name, "arm");
  ASSERT_EQ(part.motors.size(), 2u);
  EXPECT_EQ(part.motors[0].name, "shoulder_pitch");
  ASSERT_EQ(part.motors[0].drives.size(), 1u);
  EXPECT_EQ(part.motors[0].drives[0].joint, "shoulder");
  EXPECT_DOUBLE_EQ(part.motors[0].drives[0].gain, 1);
  EXPECT_DOUBLE_EQ(part.motors[0].lower, -1.5) << "limits come from the URDF joint";
  EXPECT_DOUBLE_EQ(part.motors[0].upper, 2.0);
  EXPECT_TRUE(std::isinf(part.motors[1].upper)) << "a continuous joint has no limits";
  EXPECT_EQ(arm.controllable_joint_count(), 2);
  ASSERT_EQ(arm.sensors.size(), 1u);
  EXPECT_EQ(arm.sensors[0].type, "touch");
  EXPECT_EQ(arm.sensors[0].link, "forearm");
  EXPECT_TRUE(arm.sensors[0].origin.position.isApprox(Eigen::Vector3d(0.2, 0, 0)));
}

TEST(PartMap, CoupledMotorDrivesSeveralJointsWithItsOwnLimits) {
  const RobotModel eyes = load_urdf(data_file("eyes.urdf"));
  ASSERT_EQ(eyes.parts.size(), 1u);
  const Motor& version = eyes.parts[0].motors.at(0);
  EXPECT_EQ(version.name, "eyes_version");
  ASSERT_EQ(version.drives.size(), 2u);
  EXPECT_EQ(version.drives[1].joint, "r_eye_yaw");
  EXPECT_DOUBLE_EQ(version.lower, -0.5);
  EXPECT_DOUBLE_EQ(version.upper, 0.5);
  const Motor& vergence = eyes.parts[0].motors.at(1);
  EXPECT_EQ(vergence.drives[0].joint, "l_eye_yaw") << "two motors may share a joint";
  EXPECT_DOUBLE_EQ(vergence.drives[1].gain, -0.5);
  EXPECT_EQ(eyes.controllable_joint_count(), 2) << "two motors over two joints";
  ASSERT_EQ(eyes.sensors.size(), 1u);
  EXPECT_EQ(eyes.sensors[0].type, "camera");
}

TEST(PartMap, WithoutOneEveryMovingJointIsControllable) {
  const RobotModel robot = load_urdf(data_file("r2d2_style.urdf"));
  EXPECT_TRUE(robot.part_map_file.empty());
  EXPECT_EQ(robot.controllable_joint_count(), 2);
}

}  // namespace
}  // namespace cubsim::host
