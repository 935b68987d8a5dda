// The routine as keyframes of the torso and both arms, joined by linear joint motions.
#pragma once

#include <string>
#include <vector>

namespace pick_and_place {

// Torso (pitch, roll, yaw) and the first seven arm motors (shoulder pitch, roll, yaw, elbow,
// wrist pronosupination, pitch, yaw), degrees; both arms take the same angles (the right arm
// mirrors the left, so the posture is symmetric about the sagittal plane).
struct Keyframe {
  double time = 0;
  std::string phase;
  double torso[3] = {0, 0, 0};
  double arm[7] = {0, 0, 0, 0, 0, 0, 0};
};

inline constexpr int kArmMotors = 7;

class Schedule {
 public:
  // Keyframes in increasing time; throws when there are fewer than two or times do not increase.
  explicit Schedule(std::vector<Keyframe> keys);

  // Linear interpolation at time t (held before the first and after the last keyframe).
  Keyframe at(double t) const;
  const std::vector<Keyframe>& keys() const { return keys_; }
  double end_time() const { return keys_.back().time; }

 private:
  std::vector<Keyframe> keys_;
};

// Parses "time phase torso_pitch torso_roll torso_yaw a0 .. a6" (degrees).
Keyframe parse_keyframe(const std::string& text);

}  // namespace pick_and_place
