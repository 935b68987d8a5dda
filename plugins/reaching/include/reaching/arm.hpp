// Which arm reaching uses: its part name, the five motors it learns (thesis Table 14) and the
// hand link that carries the learned hand point.
#ifndef REACHING_ARM_HPP
#define REACHING_ARM_HPP

#include <array>
#include <string>

namespace reaching {

constexpr int kArmJoints = 5;

struct Arm {
  std::string side;                            // "right" or "left"
  std::string part;                            // "right_arm"
  std::array<std::string, kArmJoints> motors;  // shoulder pitch, roll, yaw, elbow, pronosupination
  std::string hand_link;                       // "r_hand"
};

// Throws std::invalid_argument naming the accepted values for anything but "right" / "left".
Arm make_arm(const std::string& side);

// The short joint names used in CSV headers and plots, in motor order.
const std::array<std::string, kArmJoints>& joint_labels();

}  // namespace reaching

#endif  // REACHING_ARM_HPP
