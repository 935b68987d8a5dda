#include "inertial_sensor.hpp"

#include <cmath>
#include <numbers>

namespace icub {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Quaterniond rotation_of(const cubsim::Pose& p) {
  return Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized();
}
}  // namespace

InertialSensor::InertialSensor(const cubsim::Host& host, int32_t body, const cubsim::Pose& mount,
                               const Eigen::Vector3d& gravity)
    : host_(host),
      body_(body),
      mount_position_(mount[0], mount[1], mount[2]),
      mount_rotation_(rotation_of(mount)),
      gravity_(gravity) {}

std::array<double, 12> InertialSensor::update(double dt) {
  const cubsim::Pose body_pose = host_.body_pose(body_);
  const Eigen::Quaterniond body_rotation = rotation_of(body_pose);
  const Eigen::Matrix3d world_from_sensor = (body_rotation * mount_rotation_).toRotationMatrix();
  double linear[3], angular[3];
  const cubsim_host_services* s = host_.services();
  if (s->body_velocity(s->host, body_, linear, angular) != CUBSIM_OK)
    throw std::runtime_error("no velocity for the inertial sensor's body");
  const Eigen::Vector3d omega(angular[0], angular[1], angular[2]);
  // The body velocity is that of the body frame's origin; the sensor sits away from it.
  const Eigen::Vector3d lever = body_rotation * mount_position_;
  const Eigen::Vector3d velocity =
      Eigen::Vector3d(linear[0], linear[1], linear[2]) + omega.cross(lever);
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  if (previous_velocity_ && dt > 0) acceleration = (velocity - *previous_velocity_) / dt;
  previous_velocity_ = velocity;

  const Eigen::Matrix3d& r = world_from_sensor;
  const Eigen::Vector3d specific_force = r.transpose() * (acceleration - gravity_);
  const Eigen::Vector3d omega_sensor = r.transpose() * omega;
  const Eigen::Vector3d north = r.transpose() * Eigen::Vector3d::UnitX();
  std::array<double, 12> out{};
  out[0] = std::atan2(r(2, 1), r(2, 2)) / kDeg;
  out[1] = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) / kDeg;
  out[2] = std::atan2(r(1, 0), r(0, 0)) / kDeg;
  for (int i = 0; i < 3; ++i) {
    out[3 + i] = specific_force[i];
    out[6 + i] = omega_sensor[i] / kDeg;
    out[9 + i] = north[i];
  }
  return out;
}

}  // namespace icub
