#include "ground_truth.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace enactive_eval {

namespace {

Eigen::Isometry3d isometry(const double* pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(pose[3], pose[4], pose[5], pose[6]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  return t;
}

}  // namespace

bool in_basket(const Pose& object, const Basket& basket) {
  const Eigen::Vector3d local =
      isometry(basket.pose.data()).inverse() * Eigen::Vector3d(object[0], object[1], object[2]);
  return std::abs(local.x()) <= basket.inner_x / 2 && std::abs(local.y()) <= basket.inner_y / 2 &&
         local.z() >= -0.02 && local.z() <= basket.height;
}

std::set<std::string> hand_bodies_touching(const cubsim::Contacts& contacts,
                                           const std::string& object,
                                           const std::vector<std::string>& hand_prefixes) {
  const auto is_hand = [&](const std::string& body) {
    for (const std::string& p : hand_prefixes)
      if (body.rfind(p, 0) == 0) return true;
    return false;
  };
  std::set<std::string> touching;
  for (const cubsim::Contact& c : contacts.contacts) {
    if (c.body_a == object && is_hand(c.body_b)) touching.insert(c.body_b);
    if (c.body_b == object && is_hand(c.body_a)) touching.insert(c.body_a);
  }
  return touching;
}

double pixels_from_centre(const cubsim::Image& camera, const std::array<double, 3>& point) {
  const Eigen::Vector3d p =
      isometry(camera.pose.data()).inverse() * Eigen::Vector3d(point[0], point[1], point[2]);
  if (p.z() <= 0) return -1;
  const double u = camera.fx * p.x() / p.z() + camera.cx, v = camera.fy * p.y() / p.z() + camera.cy;
  return std::hypot(u - camera.width / 2.0, v - camera.height / 2.0);
}

}  // namespace enactive_eval
