// One control board of the robot (head, torso, left_arm, ...): its command port
// /<robot>/<part>/command and its state port /<robot>/<part>/state, in motor units of degrees.
// Each name in `clients` adds a command port /<robot>/<part>/command/<client>, so that several
// plugins (say reaching for the arm joints and grasping for the fingers) can command one part
// in the same tick without one's message hiding the other's.
//
// Command (JointCommand): names empty = the part's motors in order, else motor names; per
// motor a mode: POSITION (value: target in deg; ref_speed: mean speed in deg/s, <= 0 or absent
// = the plugin's ref_speed), VELOCITY (deg/s), TORQUE (N m) or IDLE.
// State (Vector of 4 n values for n motors, named "<motor>.<field>"): positions (deg), then
// velocities (deg/s), then torques (N m), then motion-done flags (1 = done).
#pragma once

#include <Eigen/Dense>
#include <cubsim/plugin.hpp>
#include <string>
#include <vector>

#include "motor_goal.hpp"
#include "motor_map.hpp"

namespace icub {

struct ControlSettings {
  double ref_speed_deg = 30;      // default mean speed of position moves
  double done_tolerance_deg = 1;  // a move is done when finished and this close
};

class PartController {
 public:
  PartController(cubsim::Plugin& plugin, const std::string& robot, const PartInfo& part,
                 const MotorMap& map, const ControlSettings& settings,
                 const std::vector<std::string>& clients);

  const PartInfo& part() const { return part_; }

  // Applies the commands that arrived since the last call on any of the part's ports. A malformed command is
  // refused with a warning naming the port; the motors keep their goals.
  void take_command(std::vector<MotorGoal>& goals, const Eigen::VectorXd& measured, double t);
  void publish(const std::vector<MotorGoal>& goals, const Eigen::VectorXd& position,
               const Eigen::VectorXd& velocity, const Eigen::VectorXd& torque, double t);

  // Starts a minimum-jerk move of motor m (global index) to `target` rad.
  void move(MotorGoal& goal, size_t motor, double target, double mean_speed, double t,
            double measured) const;

 private:
  void apply(const cubsim::JointCommand& command, std::vector<MotorGoal>& goals,
             const Eigen::VectorXd& measured, double t);
  size_t motor_slot(const std::string& name) const;  // index within the part

  cubsim::Host& host_;
  PartInfo part_;
  const MotorMap& map_;
  ControlSettings settings_;
  struct CommandPort {
    std::string name;
    cubsim::Input<cubsim::JointCommand> input;
  };
  std::vector<CommandPort> commands_;
  cubsim::Output<cubsim::Vector> state_;
  cubsim::Vector message_;
};

}  // namespace icub
