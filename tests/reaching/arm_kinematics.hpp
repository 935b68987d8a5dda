// Forward kinematics of the iCub's right arm from robots/icub.urdf (torso straight, wrist
// pitch and yaw at 0): a quick, exact source of babbling samples for the tests.
#ifndef REACHING_TESTS_ARM_KINEMATICS_HPP
#define REACHING_TESTS_ARM_KINEMATICS_HPP

#include <Eigen/Geometry>
#include <numbers>

#include "reaching/babbling_plan.hpp"

inline Eigen::Vector3d right_hand_point(const Eigen::VectorXd& degrees) {
  struct Link {
    Eigen::Vector3d origin, axis;
  };
  const Link chain[] = {{{0, -0.11, 0.1933}, {0, 1, 0}},
                        {{0, 0, 0}, {-1, 0, 0}},
                        {{0, 0, 0}, {0, 0, 1}},
                        {{0, 0, -0.15228}, {0, -1, 0}},
                        {{0, 0, 0}, {0, 0, 1}}};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int j = 0; j < 5; ++j) {
    t.translate(chain[j].origin);
    t.rotate(Eigen::AngleAxisd(degrees[j] * std::numbers::pi / 180, chain[j].axis));
  }
  t.translate(Eigen::Vector3d(0, 0, -0.1373));  // wrist; pitch and yaw at 0
  return t * Eigen::Vector3d(0, 0.035, -0.05);
}

// The five babbled joints' limits (degrees), as robots/icub.urdf gives them.
inline reaching::Range right_arm_limits() {
  reaching::Range r{Eigen::VectorXd(5), Eigen::VectorXd(5)};
  r.low << -95, 0, -37, 15.5, -90;
  r.high << 10, 160.8, 80, 106, 90;
  return r;
}

#endif  // REACHING_TESTS_ARM_KINEMATICS_HPP
