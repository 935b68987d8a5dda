// Rigid transforms between the ABI's 7-double poses, Eigen and ODE.
#pragma once

#include <cubsim/cubsim.h>
#include <ode/ode.h>

#include <Eigen/Geometry>
#include <cmath>

namespace cubsim::ode {

struct Frame {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

inline bool is_finite_pose(const double pose[CUBSIM_POSE_SIZE]) {
  for (int i = 0; i < CUBSIM_POSE_SIZE; ++i)
    if (!std::isfinite(pose[i])) return false;
  return pose[3] * pose[3] + pose[4] * pose[4] + pose[5] * pose[5] + pose[6] * pose[6] > 1e-12;
}

// Callers check is_finite_pose first; the quaternion is normalised here.
inline Frame frame_of(const double pose[CUBSIM_POSE_SIZE]) {
  Frame f;
  f.position = {pose[0], pose[1], pose[2]};
  f.orientation = Eigen::Quaterniond(pose[3], pose[4], pose[5], pose[6]).normalized();
  return f;
}

inline void write_pose(const Frame& f, double pose[CUBSIM_POSE_SIZE]) {
  pose[0] = f.position.x();
  pose[1] = f.position.y();
  pose[2] = f.position.z();
  pose[3] = f.orientation.w();
  pose[4] = f.orientation.x();
  pose[5] = f.orientation.y();
  pose[6] = f.orientation.z();
}

inline Frame compose(const Frame& a, const Frame& b) {
  return {a.position + a.orientation * b.position, a.orientation * b.orientation};
}

inline Eigen::Vector3d vector_of(const dReal* v) {
  return {v[0], v[1], v[2]};
}

inline void to_ode(const Eigen::Quaterniond& q, dQuaternion out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

inline Eigen::Quaterniond quaternion_of(const dReal* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

}  // namespace cubsim::ode
