// Conversions between the ABI's 7-double poses (x y z, w x y z) and Eigen transforms.
#pragma once

#include <cubsim/cubsim.h>

#include <Eigen/Geometry>
#include <array>

namespace camera_osmesa {

using PoseArray = std::array<double, CUBSIM_POSE_SIZE>;

inline Eigen::Isometry3d to_isometry(const double* pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  t.linear() =
      Eigen::Quaterniond(pose[3], pose[4], pose[5], pose[6]).normalized().toRotationMatrix();
  return t;
}

inline PoseArray to_pose(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  const Eigen::Vector3d p = t.translation();
  return {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
}

// Roll, pitch, yaw about fixed x, y, z axes, as URDF and the world files use them.
inline Eigen::Isometry3d from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = xyz;
  t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

// Column-major 4x4 for glMultMatrixd / glLoadMatrixd.
inline std::array<double, 16> gl_matrix(const Eigen::Isometry3d& t) {
  std::array<double, 16> m{};
  Eigen::Map<Eigen::Matrix4d>(m.data()) = t.matrix();
  return m;
}

}  // namespace camera_osmesa
