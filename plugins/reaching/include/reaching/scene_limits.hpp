// The five reaching motors' limits (degrees) from the scene's part map.
#ifndef REACHING_SCENE_LIMITS_HPP
#define REACHING_SCENE_LIMITS_HPP

#include <cubsim/cubsim.h>

#include <string>

#include "reaching/arm.hpp"
#include "reaching/range.hpp"

namespace reaching {

// Throws std::runtime_error when the robot has no such part or motor (names what is missing).
Range arm_joint_limits(const cubsim_scene& scene, const std::string& robot, const Arm& arm);

}  // namespace reaching

#endif  // REACHING_SCENE_LIMITS_HPP
