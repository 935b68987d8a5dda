// Rigid poses as cubsim carries them (x y z, then quaternion w x y z) in OpenCV's matrix types.
#pragma once

#include <array>
#include <opencv2/core.hpp>

namespace vision {

struct RigidTransform {
  cv::Matx33d rotation = cv::Matx33d::eye();
  cv::Vec3d translation{0, 0, 0};

  cv::Vec3d apply(const cv::Vec3d& p) const { return rotation * p + translation; }
  RigidTransform inverse() const {
    const cv::Matx33d rt = rotation.t();
    return {rt, -(rt * translation)};
  }
};

// pose: x y z qw qx qy qz.
inline RigidTransform from_pose(const std::array<double, 7>& pose) {
  double w = pose[3], x = pose[4], y = pose[5], z = pose[6];
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (n > 0) w /= n, x /= n, y /= n, z /= n;
  RigidTransform t;
  t.rotation = cv::Matx33d(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                           2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                           2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
  t.translation = cv::Vec3d(pose[0], pose[1], pose[2]);
  return t;
}

}  // namespace vision
