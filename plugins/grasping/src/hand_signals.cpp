#include "grasping/hand_signals.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grasping {

HandSignals::HandSignals(cubsim::Plugin& plugin, const std::string& arm_state_port,
                         const std::string& skin_port, std::vector<std::string> sensors,
                         std::vector<std::string> motors)
    : sensors_(std::move(sensors)),
      motors_(std::move(motors)),
      arm_state_(plugin.input<cubsim::Vector>(arm_state_port)),
      skin_(plugin.input<cubsim::Vector>(skin_port)) {}

std::vector<size_t> HandSignals::indices(const std::vector<std::string>& names,
                                         const std::string& suffix, const cubsim::Vector& message,
                                         const std::string& port) const {
  std::vector<size_t> out;
  for (const std::string& name : names) {
    const auto found = std::find(message.names.begin(), message.names.end(), name + suffix);
    if (found == message.names.end())
      throw std::runtime_error("grasping: " + port + " has no value '" + name + suffix +
                               "'; is the robot's hand an iCub hand with the six touch sensors "
                               "(robots/icub.parts.xml)?");
    out.push_back(static_cast<size_t>(found - message.names.begin()));
  }
  return out;
}

Eigen::VectorXd HandSignals::touch_flags() {
  Eigen::VectorXd flags = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(sensors_.size()));
  const auto skin = skin_.latest();
  if (!skin) return flags;
  if (sensor_index_.empty()) sensor_index_ = indices(sensors_, ".on", skin->payload, skin_.name());
  for (size_t i = 0; i < sensors_.size(); ++i)
    flags[static_cast<Eigen::Index>(i)] = skin->payload.values.at(sensor_index_[i]) > 0.5 ? 1 : 0;
  return flags;
}

int HandSignals::touching() {
  return static_cast<int>(touch_flags().sum());
}

std::vector<double> HandSignals::finger_positions_deg() {
  const auto state = arm_state_.latest();
  if (!state) return {};
  if (position_index_.empty())
    position_index_ = indices(motors_, ".position", state->payload, arm_state_.name());
  std::vector<double> out;
  for (size_t i : position_index_) out.push_back(state->payload.values.at(i));
  return out;
}

double HandSignals::max_finger_speed_deg() {
  const auto state = arm_state_.latest();
  if (!state) return 0.0;
  if (speed_index_.empty())
    speed_index_ = indices(motors_, ".velocity", state->payload, arm_state_.name());
  double fastest = 0;
  for (size_t i : speed_index_) fastest = std::max(fastest, std::abs(state->payload.values.at(i)));
  return fastest;
}

}  // namespace grasping
