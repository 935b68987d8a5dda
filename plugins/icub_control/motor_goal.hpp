// What one motor is asked to do, in the scene's motor units (rad, rad/s, N m).
#pragma once

#include <cubsim/cubsim.h>

#include <algorithm>
#include <cstdint>

#include "minimum_jerk.hpp"

namespace icub {

struct MotorGoal {
  int32_t mode = CUBSIM_JOINT_MODE_POSITION;
  MinimumJerk trajectory;  // position mode
  double reference = 0;    // the position the joints are sent to (position and velocity modes)
  double speed = 0;        // velocity mode, rad/s
  double torque = 0;       // torque mode, N m

  bool drives_position() const {
    return mode == CUBSIM_JOINT_MODE_POSITION || mode == CUBSIM_JOINT_MODE_VELOCITY;
  }

  // Advances the reference to time t (dt since the last call), inside [lower, upper].
  void advance(double t, double dt, double lower, double upper, double measured) {
    if (mode == CUBSIM_JOINT_MODE_POSITION) {
      reference = trajectory.position(t);
    } else if (mode == CUBSIM_JOINT_MODE_VELOCITY) {
      reference = std::clamp(reference + speed * dt, lower, upper);
    } else {
      reference = measured;  // so that a later position command starts where the joint is
    }
  }
};

}  // namespace icub
