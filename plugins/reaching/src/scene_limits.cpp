#include "reaching/scene_limits.hpp"

#include <numbers>
#include <stdexcept>

namespace reaching {

Range arm_joint_limits(const cubsim_scene& scene, const std::string& robot, const Arm& arm) {
  for (uint32_t p = 0; p < scene.part_count; ++p) {
    const cubsim_part& part = scene.parts[p];
    if (robot != part.model || arm.part != part.name) continue;
    Range limits{Eigen::VectorXd(kArmJoints), Eigen::VectorXd(kArmJoints)};
    for (int j = 0; j < kArmJoints; ++j) {
      bool found = false;
      for (uint32_t m = 0; m < part.motor_count && !found; ++m)
        if (arm.motors[j] == part.motors[m].name) {
          limits.low[j] = part.motors[m].lower * 180.0 / std::numbers::pi;
          limits.high[j] = part.motors[m].upper * 180.0 / std::numbers::pi;
          found = true;
        }
      if (!found)
        throw std::runtime_error("robot '" + robot + "' part '" + arm.part + "' has no motor '" +
                                 arm.motors[j] + "'");
    }
    return limits;
  }
  throw std::runtime_error("robot '" + robot + "' has no part '" + arm.part +
                           "': check the parameters robot and arm");
}

}  // namespace reaching
