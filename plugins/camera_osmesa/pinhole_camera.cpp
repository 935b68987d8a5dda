#include "pinhole_camera.hpp"

#include <cmath>
#include <numbers>

namespace camera_osmesa {

Intrinsics intrinsics_from_fov(int width, int height, double vertical_fov_deg, double near,
                               double far) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fy = (height / 2.0) / std::tan(vertical_fov_deg * std::numbers::pi / 360.0);
  k.fx = k.fy;
  k.cx = width / 2.0;
  k.cy = height / 2.0;
  k.near = near;
  k.far = far;
  return k;
}

std::array<double, 6> frustum(const Intrinsics& k) {
  // OpenGL puts pixel centres at half-integers, OpenCV at integers: hence the 0.5.
  const double left = -(k.cx + 0.5) * k.near / k.fx;
  const double right = left + k.width * k.near / k.fx;
  const double top = (k.cy + 0.5) * k.near / k.fy;
  const double bottom = top - k.height * k.near / k.fy;
  return {left, right, bottom, top, k.near, k.far};
}

Eigen::Isometry3d view_from_world(const Eigen::Isometry3d& camera) {
  // OpenGL's eye frame looks down -z with y up: the optical frame turned about x by 180°.
  Eigen::Isometry3d gl_from_optical = Eigen::Isometry3d::Identity();
  gl_from_optical.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return gl_from_optical * camera.inverse();
}

}  // namespace camera_osmesa
