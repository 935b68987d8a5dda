// The hand point reaching learns and reaches with: a point fixed in the hand link where a
// grasped object sits — 2.3 cm off the palm (palm normal: +y of r_hand, -y of l_hand) and 5 cm
// down the hand from the wrist, between the fingers' bases. Reaching an object's centre with
// it puts the object under the palm, where the grasping fingers close on it.
#ifndef REACHING_HAND_POINT_HPP
#define REACHING_HAND_POINT_HPP

#include <Eigen/Dense>

#include "reaching/arm.hpp"

namespace reaching {

inline Eigen::Vector3d default_hand_point(const Arm& arm) {
  return {0.0, arm.side == "right" ? 0.035 : -0.035, -0.05};
}

}  // namespace reaching

#endif  // REACHING_HAND_POINT_HPP
