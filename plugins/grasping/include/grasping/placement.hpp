// Where a test object goes "under the hand": its top face a small gap from the palm, its local
// z axis along the palm's normal, shifted across the palm by an offset in the hand's frame.
#ifndef GRASPING_PLACEMENT_HPP
#define GRASPING_PLACEMENT_HPP

#include <Eigen/Geometry>
#include <cubsim/host.hpp>

namespace grasping {

struct PalmFrame {
  Eigen::Vector3d centre;  // the palm surface's centre, hand frame
  Eigen::Vector3d normal;  // out of the palm, hand frame
  Eigen::Vector3d across;  // along the palm's width (thumb side to little finger), hand frame
  Eigen::Vector3d along;   // towards the fingertips, hand frame
};

// The iCub hand of robots/gen_icub_urdf.py: 6.5 x 6.9 cm palm, 2.4 cm thick, facing +y (right
// hand) or -y (left hand), fingers along -z. The objects' place is 1.5 cm towards the thumb and
// 5 cm from the wrist, where thumb and fingers meet round a 4-5 cm object (measured in training:
// nearer the middle of the palm the thumb misses the object and most grasps slip).
PalmFrame icub_palm(bool right_hand);

// The turn (object frame to the upright placement's frame) that lays an object on its back
// across the palm: its back (-y) to the palm, its head (+z) towards the little finger. A teddy
// bear held upright by its head hangs its body 5 cm below the palm; lying, its body touches it.
Eigen::Quaterniond lying_on_back();

// How far an object reaches from its origin along `direction` (a unit vector in its frame), from
// its collision geoms in the scene.
double extent_along(const cubsim_body& body, const Eigen::Vector3d& direction);

// The distance from an object's origin to its highest point along its local +z.
double top_height(const cubsim_body& body);

// The distance from an object's origin down to its lowest point along its local -z.
double bottom_depth(const cubsim_body& body);

// The world pose of an object whose top lies `gap` below the palm surface, its centre moved by
// `offset` (metres along the palm's width and towards the fingertips); `turn` (identity:
// upright, +z at the palm, x across it) turns the object in that place. `top` is the object's
// reach towards the palm in that turn.
cubsim::Pose pose_under_palm(const cubsim::Pose& hand, const PalmFrame& palm, double top,
                             double gap, const Eigen::Vector2d& offset,
                             const Eigen::Quaterniond& turn = Eigen::Quaterniond::Identity());

// Where an object stands upright on a horizontal table top under the palm: its centre below
// the place pose_under_palm gives, turned about the vertical to the palm's width, its top `gap`
// below the palm plane.
cubsim::Pose upright_pose_under_palm(const cubsim::Pose& hand, const PalmFrame& palm, double top,
                                     double gap, const Eigen::Vector2d& offset);

// The pose of a table-top slab of half-thickness `half_thickness` whose upper face touches the
// bottom (`bottom` below the centre) of an upright object at `object`.
cubsim::Pose support_pose_under(const cubsim::Pose& object, double bottom, double half_thickness);

// The point `distance` metres out from the palm's centre, in the world (to judge a drop).
Eigen::Vector3d palm_point(const cubsim::Pose& hand, const PalmFrame& palm, double distance);

}  // namespace grasping

#endif  // GRASPING_PLACEMENT_HPP
