#include "motor_map.hpp"

#include <cmath>
#include <stdexcept>

namespace icub {

MotorMap::MotorMap(const cubsim_scene& scene, const std::string& robot) {
  for (uint32_t p = 0; p < scene.part_count; ++p) {
    const cubsim_part& part = scene.parts[p];
    if (robot != part.model) continue;
    PartInfo info{part.name, {}};
    for (uint32_t m = 0; m < part.motor_count; ++m) {
      const cubsim_motor& motor = part.motors[m];
      MotorInfo mi{motor.name, motor.lower, motor.upper, 0, {}};
      for (uint32_t d = 0; d < motor.drive_count; ++d) {
        const size_t slot = joint_slot(scene, motor.joints[d]);
        mi.drives.push_back({slot, motor.gains[d]});
        const double speed = scene.joints[motor.joints[d]].velocity;
        if (speed > 0) {
          const double motor_speed = speed / std::abs(motor.gains[d]);
          mi.max_speed = mi.max_speed > 0 ? std::min(mi.max_speed, motor_speed) : motor_speed;
        }
      }
      info.motors.push_back(motors_.size());
      motors_.push_back(std::move(mi));
    }
    parts_.push_back(std::move(info));
  }
  if (parts_.empty())
    throw std::runtime_error("the scene has no parts for robot '" + robot +
                             "': give the robot a part map (<urdf stem>.parts.xml) or set the "
                             "'robot' parameter to a robot of the world");
  coupling_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(joints_.size()),
                                    static_cast<Eigen::Index>(motors_.size()));
  motors_of_joint_.assign(joints_.size(), {});
  for (size_t m = 0; m < motors_.size(); ++m)
    for (const Drive& d : motors_[m].drives) {
      coupling_(static_cast<Eigen::Index>(d.joint), static_cast<Eigen::Index>(m)) += d.gain;
      motors_of_joint_[d.joint].push_back(m);
    }
  inverse_ = coupling_.completeOrthogonalDecomposition().pseudoInverse();
}

size_t MotorMap::joint_slot(const cubsim_scene& scene, int32_t scene_index) {
  if (scene_index < 0 || static_cast<uint32_t>(scene_index) >= scene.joint_count)
    throw std::runtime_error("a motor drives scene joint " + std::to_string(scene_index) +
                             ", which does not exist");
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].scene_index == scene_index) return i;
  const cubsim_joint& j = scene.joints[scene_index];
  DrivenJoint driven{j.joint, scene_index, j.has_limits ? j.lower : -INFINITY,
                     j.has_limits ? j.upper : INFINITY};
  joints_.push_back(driven);
  return joints_.size() - 1;
}

}  // namespace icub
