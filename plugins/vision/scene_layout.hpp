// Random table-top scenes for the vision evaluation: a few objects of a pool, each resting on
// the table where both eyes see all of it, none hiding another in either eye.
#pragma once

#include <array>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "pose_math.hpp"

namespace vision {

// An eye as the evaluation knows it from its last image: intrinsics, size and world pose.
struct EyeView {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  RigidTransform camera_to_world;
};

struct ImageDisc {
  bool in_front = false;
  cv::Point2d centre;  // pixels
  double radius = 0;   // pixels
};

// Where a sphere of `radius` about `world` appears in the eye (its bounding disc).
ImageDisc project_disc(const EyeView& eye, const cv::Vec3d& world, double radius);

struct LayoutArea {
  double x_low = 0.17, x_high = 0.74, y_low = -0.49, y_high = 0.49;  // world, m: on the table
  double table_top = 0.55;                                           // world z, m
  double margin_px = 8;  // every object's disc this far inside both images
  double gap_px = 4;     // between any two discs in either eye
  double gap_m = 0.01;   // between footprints on the table
  int tries = 200;       // per object
};

struct PoolObject {
  int shape = 0;                // CUBSIM_SHAPE_*
  double half_height = 0;       // resting on the table: centre this far above its top, m
  double bounding_radius = 0;   // m
  double footprint_radius = 0;  // m
};

struct Placement {
  size_t object = 0;           // index into the pool
  std::array<double, 7> pose;  // world: x y z qw qx qy qz
};

// Chooses `count` distinct pool objects and places them at random in view of the first eye (and
// checked in all); fewer when there is no room left. `uniform()` gives numbers in [0, 1).
std::vector<Placement> random_layout(const std::vector<PoolObject>& pool, size_t count,
                                     const LayoutArea& area, const std::vector<EyeView>& eyes,
                                     const std::function<double()>& uniform);

}  // namespace vision
