#include "reaching/arm.hpp"

#include <stdexcept>

namespace reaching {

Arm make_arm(const std::string& side) {
  if (side != "right" && side != "left")
    throw std::invalid_argument("arm '" + side + "' is not an arm: use right or left");
  const std::string p = side == "right" ? "r_" : "l_";
  return {side,
          side + "_arm",
          {p + "shoulder_pitch", p + "shoulder_roll", p + "shoulder_yaw", p + "elbow",
           p + "wrist_prosup"},
          p + "hand"};
}

const std::array<std::string, kArmJoints>& joint_labels() {
  static const std::array<std::string, kArmJoints> labels = {
      "shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_prosup"};
  return labels;
}

}  // namespace reaching
