// A pinhole camera in OpenCV's conventions (x right, y down, z forward; pixel (u, v) is the
// centre of column u, row v from the top) and the OpenGL projection and view that reproduce it.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace camera_osmesa {

struct Intrinsics {
  int width = 320, height = 240;
  double fx = 257.34, fy = 257.34, cx = 160, cy = 120;
  double near = 0.04, far = 100;
};

// Intrinsics of a camera with the given vertical field of view (degrees) and a centred
// principal point.
Intrinsics intrinsics_from_fov(int width, int height, double vertical_fov_deg, double near,
                               double far);

// glFrustum arguments: left, right, bottom, top, near, far.
std::array<double, 6> frustum(const Intrinsics& k);

// The OpenGL modelview for a camera whose optical frame has world pose `camera`.
Eigen::Isometry3d view_from_world(const Eigen::Isometry3d& camera);

}  // namespace camera_osmesa
