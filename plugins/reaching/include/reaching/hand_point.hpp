// The hand point reaching learns and reaches with: a point fixed in the hand link where a
// grasped object's centre sits — 2.8 cm off the palm (palm normal: +y of r_hand, -y of l_hand),
// 1.5 cm towards the thumb and 7.5 cm down the hand from the wrist, under the fingers' bases.
// Why there: at table height the arm cannot hold the palm level (the fingertips point 15-25°
// down with the wrist at its limit), and a cube centred there is the one the grasping network
// closes on and lifts from the table (worlds/reaching_grasp.world.xml); nearer the wrist the
// fingers close in front of it, nearer the palm the palm rests on its top.
#ifndef REACHING_HAND_POINT_HPP
#define REACHING_HAND_POINT_HPP

#include <Eigen/Dense>

#include "reaching/arm.hpp"

namespace reaching {

inline Eigen::Vector3d default_hand_point(const Arm& arm) {
  return {0.015, arm.side == "right" ? 0.040 : -0.040, -0.075};
}

}  // namespace reaching

#endif  // REACHING_HAND_POINT_HPP
