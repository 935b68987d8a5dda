#include "grasping/placement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grasping {

namespace {

Eigen::Quaterniond rotation_of(const cubsim::Pose& pose) {
  return Eigen::Quaterniond(pose[3], pose[4], pose[5], pose[6]).normalized();
}

Eigen::Vector3d position_of(const cubsim::Pose& pose) {
  return {pose[0], pose[1], pose[2]};
}

// How far a geom reaches from its body's origin along `direction` (a unit vector, body frame).
double reach_along(const cubsim_geom& g, const Eigen::Vector3d& direction) {
  const Eigen::Quaterniond q(g.pose[3], g.pose[4], g.pose[5], g.pose[6]);
  // The direction in the geom's own frame.
  const Eigen::Vector3d d = q.normalized().conjugate() * direction;
  const double centre = direction.dot(Eigen::Vector3d(g.pose[0], g.pose[1], g.pose[2]));
  switch (g.shape) {
    case CUBSIM_SHAPE_SPHERE:
      return centre + g.dims[0];
    case CUBSIM_SHAPE_CYLINDER:  // radius across its axis, half its length along it
      return centre + std::abs(d.z()) * g.dims[1] / 2 +
             std::sqrt(std::max(0.0, 1 - d.z() * d.z())) * g.dims[0];
    default:
      return centre + (std::abs(d.x()) * g.dims[0] + std::abs(d.y()) * g.dims[1] +
                       std::abs(d.z()) * g.dims[2]) /
                          2;
  }
}

}  // namespace

PalmFrame icub_palm(bool right_hand) {
  const double side = right_hand ? 1.0 : -1.0;
  return {{0.015, side * 0.012, -0.05}, {0.0, side, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, -1.0}};
}

Eigen::Quaterniond lying_on_back() {
  Eigen::Matrix3d axes;  // columns: the object's x, y, z in the upright placement's frame
  axes << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return Eigen::Quaterniond(axes);
}

double extent_along(const cubsim_body& body, const Eigen::Vector3d& direction) {
  double extent = 0;
  for (uint32_t i = 0; i < body.geom_count; ++i) {
    const cubsim_geom& g = body.geoms[i];
    if (g.collides) extent = std::max(extent, reach_along(g, direction));
  }
  return extent;
}

double top_height(const cubsim_body& body) {
  return extent_along(body, Eigen::Vector3d::UnitZ());
}

double bottom_depth(const cubsim_body& body) {
  return extent_along(body, -Eigen::Vector3d::UnitZ());
}

cubsim::Pose pose_under_palm(const cubsim::Pose& hand, const PalmFrame& palm, double top,
                             double gap, const Eigen::Vector2d& offset,
                             const Eigen::Quaterniond& turn) {
  const Eigen::Quaterniond hand_rotation = rotation_of(hand);
  const Eigen::Vector3d local =
      palm.centre + palm.normal * (top + gap) + palm.across * offset[0] + palm.along * offset[1];
  const Eigen::Vector3d centre = position_of(hand) + hand_rotation * local;
  // The object's +z points at the palm, its x along the palm's width.
  Eigen::Matrix3d axes;
  axes.col(2) = -palm.normal;
  axes.col(0) = palm.across;
  axes.col(1) = axes.col(2).cross(axes.col(0));
  const Eigen::Quaterniond q = (hand_rotation * Eigen::Quaterniond(axes) * turn).normalized();
  return {centre.x(), centre.y(), centre.z(), q.w(), q.x(), q.y(), q.z()};
}

cubsim::Pose upright_pose_under_palm(const cubsim::Pose& hand, const PalmFrame& palm, double top,
                                     double gap, const Eigen::Vector2d& offset) {
  const cubsim::Pose tilted = pose_under_palm(hand, palm, top, gap, offset);
  const Eigen::Quaterniond hand_rotation = rotation_of(hand);
  const Eigen::Vector3d normal = hand_rotation * palm.normal;
  const Eigen::Vector3d on_palm = position_of(hand) + hand_rotation * palm.centre;
  if (std::abs(normal.z()) < 0.5)
    throw std::runtime_error(
        "the palm does not face down (its normal is more than 60 degrees from vertical): an "
        "object cannot stand on a table under it");
  // The palm plane's height above the object's centre, then the object's top `gap` below it.
  const double cx = tilted[0], cy = tilted[1];
  const double plane_z =
      on_palm.z() -
      (normal.x() * (cx - on_palm.x()) + normal.y() * (cy - on_palm.y())) / normal.z();
  const Eigen::Vector3d across = hand_rotation * palm.across;
  const double yaw = std::atan2(across.y(), across.x());
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return {cx, cy, plane_z - gap - top, q.w(), q.x(), q.y(), q.z()};
}

cubsim::Pose support_pose_under(const cubsim::Pose& object, double bottom, double half_thickness) {
  cubsim::Pose support = object;
  support[2] = object[2] - bottom - half_thickness;
  return support;
}

Eigen::Vector3d palm_point(const cubsim::Pose& hand, const PalmFrame& palm, double distance) {
  return position_of(hand) + rotation_of(hand) * (palm.centre + palm.normal * distance);
}

}  // namespace grasping
