#include "grasping/hand_layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace grasping {

std::string checked_hand(const std::string& hand) {
  if (hand != "right" && hand != "left")
    throw std::invalid_argument("parameter 'hand' = '" + hand + "': use right or left");
  return hand;
}

std::vector<std::string> finger_motor_names(const std::string& hand) {
  const std::string prefix = checked_hand(hand) == "right" ? "r_" : "l_";
  std::vector<std::string> names;
  for (const FingerMotor& m : kFingerMotorTable) names.push_back(prefix + m.suffix);
  return names;
}

std::vector<std::string> sensor_names(const std::string& hand) {
  const std::string side = checked_hand(hand);
  std::vector<std::string> names;
  for (const char* s : kSensorNames) names.push_back(side + "_" + s);
  return names;
}

double to_degrees(int motor, double normalised) {
  const FingerMotor& m = kFingerMotorTable.at(static_cast<size_t>(motor));
  return m.open_deg + std::clamp(normalised, 0.0, 1.0) * (m.closed_deg - m.open_deg);
}

double to_normalised(int motor, double degrees) {
  const FingerMotor& m = kFingerMotorTable.at(static_cast<size_t>(motor));
  return std::clamp((degrees - m.open_deg) / (m.closed_deg - m.open_deg), 0.0, 1.0);
}

}  // namespace grasping
