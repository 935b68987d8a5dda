#include "gaze_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace vision {

namespace {
constexpr double kDegrees = 180.0 / std::numbers::pi;
enum Motor { kNeckPitch, kNeckRoll, kNeckYaw, kEyesTilt, kVersion, kVergence };
}  // namespace

std::array<double, 6> GazeController::velocities(const std::array<double, 6>& head,
                                                 const std::optional<TargetAngles>& target) const {
  // A motor within half a degree of a limit counts as at it: the joint stops just short of it.
  constexpr double kLimitMargin = 0.5;
  const auto into_limit = [&](size_t i, double velocity) {
    return (head[i] <= settings_.lower[i] + kLimitMargin && velocity < 0) ||
           (head[i] >= settings_.upper[i] - kLimitMargin && velocity > 0);
  };
  std::array<double, 6> v{};
  if (!target) {
    for (size_t i = 0; i < 6; ++i) v[i] = settings_.home_gain * (settings_.home[i] - head[i]);
  } else {
    const TargetAngles& t = *target;
    // Yaw and tilt are positive to the left and up; image x is right, y down.
    const double eye = settings_.eye_gain * kDegrees;
    v[kVersion] = -eye * (t.left_x + t.right_x) / 2;
    v[kVergence] = eye * (t.left_x - t.right_x);
    v[kEyesTilt] = -eye * (t.left_y + t.right_y) / 2;
    // The neck takes over the eyes' offset; the eyes counter-rotate by as much (vestibulo-ocular
    // style), so the target stays where it is in the images. A neck held at its limit does not
    // move, so the eyes must not counter-rotate for it (they would drift off the target).
    double neck_yaw = settings_.neck_gain * head[kVersion];
    double neck_pitch = settings_.neck_gain * head[kEyesTilt];
    if (into_limit(kNeckYaw, neck_yaw)) neck_yaw = 0;
    if (into_limit(kNeckPitch, neck_pitch)) neck_pitch = 0;
    v[kNeckYaw] = neck_yaw;
    v[kVersion] -= neck_yaw;
    v[kNeckPitch] = neck_pitch;
    v[kEyesTilt] -= neck_pitch;
    v[kNeckRoll] = settings_.home_gain * (settings_.home[kNeckRoll] - head[kNeckRoll]);
  }
  for (size_t i = 0; i < 6; ++i) {
    const double cap = (i <= kNeckYaw) ? settings_.max_neck_speed : settings_.max_eye_speed;
    v[i] = std::clamp(v[i], -cap, cap);
    if (into_limit(i, v[i])) v[i] = 0;  // do not push further into a limit
  }
  return v;
}

double vergence_distance(double vergence, double version, double baseline) {
  if (vergence <= 1e-6) return std::numeric_limits<double>::infinity();
  // Left eye at +b/2 turned to yaw version - vergence/2, right eye at -b/2 turned to
  // version + vergence/2 (yaw positive to the left, from straight ahead).
  const double left_yaw = version - vergence / 2, right_yaw = version + vergence / 2;
  // Rays: (cos, sin) from (0, +-b/2); solve for the meeting point.
  const double half = baseline / 2;
  const double denominator = std::sin(right_yaw - left_yaw);
  const double s = 2 * half * std::cos(right_yaw) / denominator;  // along the left ray
  const double x = s * std::cos(left_yaw), y = half + s * std::sin(left_yaw);
  return std::hypot(x, y);
}

}  // namespace vision
