// Poses as the host gives them (x y z qw qx qy qz) and the robot's root frame, in which every
// reaching position is expressed (the frame of /vision/objects root_x/y/z).
#ifndef REACHING_FRAMES_HPP
#define REACHING_FRAMES_HPP

#include <Eigen/Geometry>
#include <array>

namespace reaching {

using HostPose = std::array<double, 7>;

inline Eigen::Isometry3d to_isometry(const HostPose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p[0], p[1], p[2]));
  t.rotate(Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized());
  return t;
}

// A point fixed in a body (offset in the body frame), in the root frame.
inline Eigen::Vector3d point_in_root(const HostPose& root, const HostPose& body,
                                     const Eigen::Vector3d& offset) {
  return to_isometry(root).inverse() * (to_isometry(body) * offset);
}

inline Eigen::Vector3d root_to_world(const HostPose& root, const Eigen::Vector3d& point) {
  return to_isometry(root) * point;
}

inline Eigen::Vector3d world_to_root(const HostPose& root, const Eigen::Vector3d& point) {
  return to_isometry(root).inverse() * point;
}

}  // namespace reaching

#endif  // REACHING_FRAMES_HPP
