#include "nmft/teacher_robot.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace nmft {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Table 4 sizes (metres) and where the parts sit on the robot.
constexpr double kShoulderHeight = 1.05;  // centre of the shoulder cubes above the ground
constexpr double kShoulderOffset = 0.25;  // torso centre to shoulder cube centre (sideways)
constexpr double kCube = 0.25;
constexpr double kArmLength = 0.75;
// The box the arm segments' centres can reach, for normalising positions to [0, 1].
constexpr double kReach = 2.0;

Eigen::Matrix<double, 7, 1> pose_of(const Eigen::Isometry3d& frame) {
  const Eigen::Quaterniond q(frame.rotation());
  Eigen::Matrix<double, 7, 1> p;
  p << frame.translation(), q.w(), q.x(), q.y(), q.z();
  return p;
}

// Segment poses of one arm; side = +1 for the left arm (towards +y), -1 for the right.
std::array<Eigen::Matrix<double, 7, 1>, 3> arm_poses(const ArmAngles& a, double side) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  // The arm's frame: x along the arm (outwards), z up. Yaw turns it towards the front (+x of
  // the robot) for both arms, elevation lifts it.
  Eigen::Isometry3d shoulder = Eigen::Isometry3d::Identity();
  shoulder.translate(Vector3d(0, side * kShoulderOffset, kShoulderHeight));
  shoulder.rotate(AngleAxisd(side * std::numbers::pi / 2, Vector3d::UnitZ()));  // x outwards
  shoulder.rotate(AngleAxisd(-side * a[0], Vector3d::UnitZ()));
  Eigen::Isometry3d upper = shoulder;
  upper.translate(Vector3d(kCube / 2, 0, 0));
  upper.rotate(AngleAxisd(-a[1], Vector3d::UnitY()));
  upper.translate(Vector3d(kArmLength / 2, 0, 0));
  Eigen::Isometry3d lower = upper;
  lower.translate(Vector3d(kArmLength / 2, 0, 0));
  lower.rotate(AngleAxisd(-a[2], Vector3d::UnitY()));
  lower.translate(Vector3d(kArmLength / 2, 0, 0));
  return {pose_of(shoulder), pose_of(upper), pose_of(lower)};
}

double normalise(double value, const JointLimits& l) {
  return (value - l.lower) / (l.upper - l.lower);
}

ArmAngles deg(double yaw, double elevation, double elbow) {
  return {yaw * kDeg, elevation * kDeg, elbow * kDeg};
}

}  // namespace

const std::array<JointLimits, 3>& arm_joint_limits() {
  static const std::array<JointLimits, 3> limits{
      {{-90 * kDeg, 90 * kDeg}, {-90 * kDeg, 90 * kDeg}, {0, 135 * kDeg}}};
  return limits;
}

std::array<Eigen::Matrix<double, 7, 1>, 6> arm_segment_poses(const TeacherPosture& posture) {
  const auto right = arm_poses(posture.right, -1);
  const auto left = arm_poses(posture.left, +1);
  return {right[0], right[1], right[2], left[0], left[1], left[2]};
}

Eigen::VectorXd posture_features(const TeacherPosture& posture) {
  Eigen::VectorXd f(42);
  const auto poses = arm_segment_poses(posture);
  for (int s = 0; s < 6; ++s) {
    f.segment<2>(7 * s) = (poses[s].head<2>().array() + kReach) / (2 * kReach);
    f[7 * s + 2] = (poses[s][2] - kShoulderHeight + kReach) / (2 * kReach);
    // A quaternion and its negation are one rotation: keep w >= 0 so that equal postures
    // always give equal features.
    const double sign = poses[s][3] < 0 ? -1.0 : 1.0;
    f.segment<4>(7 * s + 3) = (sign * poses[s].tail<4>().array() + 1.0) / 2.0;
  }
  return f;
}

Eigen::VectorXd joint_features(const TeacherPosture& posture) {
  const auto& limits = arm_joint_limits();
  Eigen::VectorXd f(6);
  for (int j = 0; j < 3; ++j) {
    f[j] = normalise(posture.left[j], limits[j]);
    f[3 + j] = normalise(posture.right[j], limits[j]);
  }
  return f;
}

TeacherPosture posture_from_joint_features(const Eigen::VectorXd& features) {
  if (features.size() < 6) throw std::invalid_argument("a posture needs 6 joint features");
  const auto& limits = arm_joint_limits();
  TeacherPosture p{"imitated", {}, {}};
  for (int j = 0; j < 3; ++j) {
    const double span = limits[j].upper - limits[j].lower;
    p.left[j] = limits[j].lower + features[j] * span;
    p.right[j] = limits[j].lower + features[3 + j] * span;
  }
  return p;
}

std::vector<TeacherPosture> basic_postures() {
  return {{"resting, arms open", deg(0, 0, 0), deg(0, 0, 0)},
          {"left arm in front", deg(90, 0, 0), deg(0, 0, 0)},
          {"right arm in front", deg(0, 0, 0), deg(90, 0, 0)},
          {"both arms in front", deg(90, 0, 0), deg(90, 0, 0)},
          {"both arms down", deg(0, -90, 0), deg(0, -90, 0)}};
}

std::vector<ArmAngles> left_arm_gestures() {
  return {deg(0, -90, 0), deg(0, -45, 0), deg(0, 0, 0),    deg(0, 45, 0),
          deg(0, 90, 0),  deg(90, 0, 0),  deg(45, -45, 0), deg(90, 0, 90)};
}

std::vector<ArmAngles> right_arm_gestures() {
  return {deg(0, -90, 0),  deg(0, -45, 0), deg(0, 0, 0),   deg(0, 45, 0),   deg(0, 90, 0),
          deg(45, -45, 0), deg(45, 0, 0),  deg(45, 45, 0), deg(90, -45, 0), deg(90, 0, 0),
          deg(90, 45, 0),  deg(0, 0, 90),  deg(90, 0, 90), deg(0, 45, 90)};
}

std::vector<TeacherPosture> two_arm_actions() {
  std::vector<TeacherPosture> actions;
  const auto lefts = left_arm_gestures();
  const auto rights = right_arm_gestures();
  for (size_t l = 0; l < lefts.size(); ++l)
    for (size_t r = 0; r < rights.size(); ++r)
      actions.push_back({"action " + std::to_string(actions.size() + 1), lefts[l], rights[r]});
  return actions;
}

}  // namespace nmft
