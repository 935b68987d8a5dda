// The head's inertial sensor, read like the iCub's 12-value inertial message:
//   0-2  orientation: roll, pitch, yaw of the sensor frame in the world (deg, Z-Y-X Euler angles)
//   3-5  linear acceleration: specific force in the sensor frame, as an accelerometer measures
//        it (m/s^2; at rest it reads +9.81 along the sensor's up axis)
//   6-8  angular velocity in the sensor frame (deg/s)
//   9-11 magnetometer: the world's x axis (taken as magnetic north, unit field) in the sensor
//        frame
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cubsim/plugin.hpp>
#include <optional>

namespace icub {

class InertialSensor {
 public:
  // body: scene body index; mount: the sensor's pose in the body frame.
  InertialSensor(const cubsim::Host& host, int32_t body, const cubsim::Pose& mount,
                 const Eigen::Vector3d& gravity);

  // Reads the body's pose and velocity now; dt is the time since the previous update (the
  // acceleration is the change of the sensor point's velocity over it).
  std::array<double, 12> update(double dt);

 private:
  const cubsim::Host& host_;
  int32_t body_;
  Eigen::Vector3d mount_position_;
  Eigen::Quaterniond mount_rotation_;
  Eigen::Vector3d gravity_;
  std::optional<Eigen::Vector3d> previous_velocity_;
};

}  // namespace icub
