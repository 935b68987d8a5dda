// The five reaching motors as read from an icub_control part state (`<motor>.position`,
// `<motor>.done`) and as sent to it (a POSITION JointCommand by motor name).
#ifndef REACHING_ARM_STATE_HPP
#define REACHING_ARM_STATE_HPP

#include <Eigen/Dense>
#include <cubsim/messages.hpp>
#include <optional>

#include "reaching/arm.hpp"

namespace reaching {

struct ArmState {
  Eigen::VectorXd positions;  // degrees, motor order
  bool done = false;          // every one of the five motors finished its move
};

// Empty when the message lacks one of the motors (e.g. the wrong part's state).
std::optional<ArmState> read_arm_state(const Arm& arm, const cubsim::Vector& part_state);

cubsim::JointCommand position_command(const Arm& arm, const Eigen::VectorXd& degrees,
                                      double ref_speed_deg);

}  // namespace reaching

#endif  // REACHING_ARM_STATE_HPP
