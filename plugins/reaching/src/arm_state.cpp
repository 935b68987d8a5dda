#include "reaching/arm_state.hpp"

#include <algorithm>

namespace reaching {

namespace {
std::optional<double> value_named(const cubsim::Vector& v, const std::string& name) {
  const auto it = std::find(v.names.begin(), v.names.end(), name);
  if (it == v.names.end()) return std::nullopt;
  const auto at = static_cast<size_t>(it - v.names.begin());
  if (at >= v.values.size()) return std::nullopt;
  return v.values[at];
}
}  // namespace

std::optional<ArmState> read_arm_state(const Arm& arm, const cubsim::Vector& part_state) {
  ArmState state{Eigen::VectorXd(kArmJoints), true};
  for (int j = 0; j < kArmJoints; ++j) {
    const auto position = value_named(part_state, arm.motors[j] + ".position");
    const auto done = value_named(part_state, arm.motors[j] + ".done");
    if (!position || !done) return std::nullopt;
    state.positions[j] = *position;
    state.done = state.done && *done > 0.5;
  }
  return state;
}

cubsim::JointCommand position_command(const Arm& arm, const Eigen::VectorXd& degrees,
                                      double ref_speed_deg) {
  cubsim::JointCommand c;
  for (int j = 0; j < kArmJoints; ++j) {
    c.names.push_back(arm.motors[j]);
    c.modes.push_back(CUBSIM_JOINT_MODE_POSITION);
    c.values.push_back(degrees[j]);
    c.ref_speed.push_back(ref_speed_deg);
  }
  return c;
}

}  // namespace reaching
