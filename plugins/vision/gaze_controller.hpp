// Gaze control of the iCub head: the eyes (tilt, version, vergence) turn to bring the target to
// the centre of both images, and the neck (pitch, yaw) follows the eyes so that they come back
// towards the middle of their range while the target stays centred. Commands are joint
// velocities in degrees per second for the six head motors in part order (neck pitch, roll, yaw,
// eyes tilt, version, vergence).
#pragma once

#include <array>
#include <optional>

namespace vision {

struct GazeSettings {
  double eye_gain = 6.0;       // 1/s: eye velocity per radian of image error
  double neck_gain = 2.0;      // 1/s: neck velocity per radian of eye offset
  double max_eye_speed = 120;  // deg/s
  double max_neck_speed = 60;  // deg/s
  double home_gain = 3.0;      // 1/s, towards the home posture when there is no target
  std::array<double, 6> home{-30, 0, 0, -15, 0, 5};  // degrees
  std::array<double, 6> lower{-40, -70, -55, -35, -50, 0};
  std::array<double, 6> upper{30, 60, 55, 15, 52, 90};
};

// Where the target is in each eye, as angles from the optical axis (radians; x right, y down).
struct TargetAngles {
  double left_x = 0, left_y = 0, right_x = 0, right_y = 0;
};

class GazeController {
 public:
  explicit GazeController(const GazeSettings& settings) : settings_(settings) {}
  // head: current motor positions, degrees. target: none = go home.
  std::array<double, 6> velocities(const std::array<double, 6>& head,
                                   const std::optional<TargetAngles>& target) const;
  // Where the head goes with no target (a search posture, or the home posture again).
  void look_at(const std::array<double, 6>& posture) { settings_.home = posture; }

 private:
  GazeSettings settings_;
};

// Distance (m) from the midpoint of the eyes to the point both optical axes meet, from the
// vergence angle (rad) and the version (rad): the triangle of the baseline and the two axes.
double vergence_distance(double vergence, double version, double baseline);

}  // namespace vision
