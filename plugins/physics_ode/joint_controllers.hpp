// What each joint is asked to do (position, velocity, torque or nothing) and how that
// becomes motor settings and torques before every ODE step. Position mode is a PID on the
// joint position whose output is the speed the joint's velocity motor must reach, with the
// joint's effort limit as the motor's force limit, as the iCub simulator drives its joints.
#pragma once

#include <vector>

#include "joint_set.hpp"

namespace cubsim::ode {

struct JointGoal {
  int32_t mode = CUBSIM_JOINT_MODE_IDLE;
  double value = 0;      // target position, speed or effort
  double ref_speed = 0;  // position mode: speed limit, <= 0 none
  double integral = 0;   // of the position error, rad s
  double previous_error = 0;
  bool has_previous = false;
  double held_time = 0;  // s since the target last changed
};

class JointControllers {
 public:
  JointControllers(JointSet& joints, const PidGains& gains, bool hold_initial, Host& host);

  // Throws for an unknown mode or a non-finite value, naming the joint.
  void command(size_t joint, int32_t mode, double value, double ref_speed);
  // Sets every joint's motor and adds its torques for an ODE step of dt.
  void apply(double dt);

  const JointGoal& goal(size_t joint) const { return goals_[joint]; }

  void save(StateWriter& out) const;
  void load(StateReader& in, uint32_t version);  // version of the blob: 1 had no held_time

 private:
  double position_speed(size_t joint, double dt);
  double max_effort(size_t joint) const;

  void warn_if_moving_frozen(size_t joint, int32_t mode, double value);

  JointSet& joints_;
  Host& host_;
  std::vector<bool> warned_frozen_;
  PidGains gains_;
  std::vector<JointGoal> goals_;
};

}  // namespace cubsim::ode
