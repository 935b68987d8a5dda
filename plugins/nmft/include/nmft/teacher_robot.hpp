// The teacher robot's arms (thesis Table 4): per arm a shoulder cube, an upper arm and a
// lower arm, with three hinges each:
//   shoulder  (torso -> shoulder cube): yaw about the vertical, 0 = arm sideways, +90° = forward
//   upper arm (shoulder -> upper arm):  elevation, 0 = horizontal, +90° = straight up
//   elbow     (upper arm -> lower arm): flexion in the elevation plane, 0 = straight
// The same geometry is in robots/teacher_learner_robot.urdf; forward kinematics here give the
// segment poses the simulated teacher shows, without running the physics.
#ifndef NMFT_TEACHER_ROBOT_HPP
#define NMFT_TEACHER_ROBOT_HPP

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

namespace nmft {

// One arm's joint angles in radians: shoulder yaw, upper-arm elevation, elbow flexion.
using ArmAngles = std::array<double, 3>;

struct TeacherPosture {
  std::string name;
  ArmAngles left{}, right{};
};

struct JointLimits {
  double lower, upper;  // radians
};

// Limits of the shoulder, upper-arm and elbow joints (the same for both arms).
const std::array<JointLimits, 3>& arm_joint_limits();

// World poses (x y z, then quaternion w x y z) of the six arm segments, in the order the
// thesis lists them: right shoulder, right upper arm, right lower arm, then the left ones.
std::array<Eigen::Matrix<double, 7, 1>, 6> arm_segment_poses(const TeacherPosture& posture);

// The 42 posture features of simulation 2: the 7 pose values of each segment, normalised to
// [0, 1] (positions over the robot's reach, quaternion components from [-1, 1]).
Eigen::VectorXd posture_features(const TeacherPosture& posture);
// The 6 joint-angle features of simulations 4–6, each normalised over its joint's limits:
// left shoulder, left upper arm, left elbow, right shoulder, right upper arm, right elbow.
Eigen::VectorXd joint_features(const TeacherPosture& posture);
// Back from normalised joint features to angles (what the learner imitates).
TeacherPosture posture_from_joint_features(const Eigen::VectorXd& features);

// Simulation 2's five postures: resting with both arms open, left arm in front, right arm in
// front, both arms in front, both arms down.
std::vector<TeacherPosture> basic_postures();

// One-arm gestures, semaphore-like (arm down, low, out, high, up, forward, bent, ...).
std::vector<ArmAngles> left_arm_gestures();   // 8
std::vector<ArmAngles> right_arm_gestures();  // 14
// The 112 two-arm actions: every left gesture with every right gesture.
std::vector<TeacherPosture> two_arm_actions();

}  // namespace nmft

#endif  // NMFT_TEACHER_ROBOT_HPP
