// The robot's motors as the scene's part map describes them, and the linear coupling between
// motor positions m and URDF joint positions q: q = A m (A holds the drives' gains). Several
// motors may drive one joint (eye version and vergence); their contributions add up.
#pragma once

#include <cubsim/cubsim.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace icub {

struct Drive {
  size_t joint = 0;  // index into MotorMap::joints()
  double gain = 1;
};

struct MotorInfo {
  std::string name;
  double lower = 0, upper = 0;  // rad (motor units of the scene)
  double max_speed = 0;         // rad/s of the motor, from its joints' velocity limits; 0: none
  std::vector<Drive> drives;
};

struct PartInfo {
  std::string name;
  std::vector<size_t> motors;  // indices into MotorMap::motors(), in the part's order
};

struct DrivenJoint {
  std::string urdf_name;
  int32_t scene_index = -1;
  double lower = 0, upper = 0;  // rad
};

class MotorMap {
 public:
  // Throws when the scene has no part for `robot` or a part refers to an unknown joint.
  MotorMap(const cubsim_scene& scene, const std::string& robot);

  const std::vector<MotorInfo>& motors() const { return motors_; }
  const std::vector<PartInfo>& parts() const { return parts_; }
  const std::vector<DrivenJoint>& joints() const { return joints_; }

  // q = A m
  Eigen::VectorXd joints_from_motors(const Eigen::VectorXd& motors) const {
    return coupling_ * motors;
  }
  // The motor positions that best explain the joints (least squares; exact for the iCub).
  Eigen::VectorXd motors_from_joints(const Eigen::VectorXd& joints) const {
    return inverse_ * joints;
  }
  // Virtual work: a motor's torque is the gain-weighted sum of its joints' torques.
  Eigen::VectorXd motor_torques(const Eigen::VectorXd& joint_torques) const {
    return coupling_.transpose() * joint_torques;
  }
  // Motors driving joint j.
  const std::vector<size_t>& motors_of_joint(size_t j) const { return motors_of_joint_[j]; }

 private:
  size_t joint_slot(const cubsim_scene& scene, int32_t scene_index);

  std::vector<MotorInfo> motors_;
  std::vector<PartInfo> parts_;
  std::vector<DrivenJoint> joints_;
  std::vector<std::vector<size_t>> motors_of_joint_;
  Eigen::MatrixXd coupling_, inverse_;
};

}  // namespace icub
