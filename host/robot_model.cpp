#include "robot_model.hpp"

#include <cubsim/cubsim.h>

#include <algorithm>

namespace cubsim::host {

Eigen::Isometry3d Transform::isometry() const {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.translation() = position;
  result.linear() = rotation.toRotationMatrix();
  return result;
}

Eigen::Quaterniond rotation_from_rpy(const Eigen::Vector3d& rpy) {
  const Eigen::AngleAxisd roll(rpy.x(), Eigen::Vector3d::UnitX());
  const Eigen::AngleAxisd pitch(rpy.y(), Eigen::Vector3d::UnitY());
  const Eigen::AngleAxisd yaw(rpy.z(), Eigen::Vector3d::UnitZ());
  return (yaw * pitch * roll).normalized();
}

double RobotModel::total_mass() const {
  double mass = 0;
  for (const Link& link : links) {
    if (link.inertial) mass += link.inertial->mass;
  }
  return mass;
}

int RobotModel::controllable_joint_count() const {
  if (!parts.empty()) {
    int motors = 0;
    for (const Part& part : parts) motors += static_cast<int>(part.motors.size());
    return motors;
  }
  return static_cast<int>(std::count_if(joints.begin(), joints.end(), [](const Joint& joint) {
    return joint.type != CUBSIM_JOINT_FIXED;
  }));
}

const Link* RobotModel::find_link(const std::string& link_name) const {
  auto found = std::find_if(links.begin(), links.end(),
                            [&](const Link& link) { return link.name == link_name; });
  return found == links.end() ? nullptr : &*found;
}

const Joint* RobotModel::find_joint(const std::string& joint_name) const {
  auto found = std::find_if(joints.begin(), joints.end(),
                            [&](const Joint& joint) { return joint.name == joint_name; });
  return found == joints.end() ? nullptr : &*found;
}

}  // namespace cubsim::host
