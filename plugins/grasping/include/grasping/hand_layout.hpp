// The hand as the grasping network sees it: the six touch sensors in the network's input order
// and the eight finger motors of the thesis's Table 16 in its output order, with the iCub motor
// ranges that map a normalised output (0 open, 1 closed) to degrees.
#ifndef GRASPING_HAND_LAYOUT_HPP
#define GRASPING_HAND_LAYOUT_HPP

#include <array>
#include <string>
#include <vector>

namespace grasping {

constexpr int kTouchSensors = 6;
constexpr int kFingerMotors = 8;

// Input order of Figure 46: palm, thumb, index, middle, ring, little.
constexpr std::array<const char*, kTouchSensors> kSensorNames = {"palm",   "thumb", "index",
                                                                 "middle", "ring",  "little"};

struct FingerMotor {
  const char* suffix;  // the motor is "<r|l>_<suffix>"
  double open_deg;     // output 0
  double closed_deg;   // output 1
};

// Table 16: thumb opposition, thumb proximal, thumb distal, index proximal, index distal,
// middle proximal, middle distal, ring and little (one coupled motor).
constexpr std::array<FingerMotor, kFingerMotors> kFingerMotorTable = {{
    {"thumb_oppose", 10.0, 90.0},
    {"thumb_proximal", 0.0, 90.0},
    {"thumb_distal", 0.0, 180.0},
    {"index_proximal", 0.0, 90.0},
    {"index_distal", 0.0, 180.0},
    {"middle_proximal", 0.0, 90.0},
    {"middle_distal", 0.0, 180.0},
    {"pinky", 0.0, 270.0},
}};

// "right" or "left"; anything else throws naming the parameter and the accepted values.
std::string checked_hand(const std::string& hand);
// "r_thumb_oppose", ... for the hand.
std::vector<std::string> finger_motor_names(const std::string& hand);
// "right_palm", ... : the skin sensor names in the network's input order.
std::vector<std::string> sensor_names(const std::string& hand);

double to_degrees(int motor, double normalised);
double to_normalised(int motor, double degrees);

}  // namespace grasping

#endif  // GRASPING_HAND_LAYOUT_HPP
