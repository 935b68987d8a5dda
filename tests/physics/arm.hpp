// The joint-control tests' arm: a 1 kg bob (a 3 cm solid sphere) 0.25 m from a hinge at
// (0, 0, 1), starting horizontal along +y, on one joint "arm/elbow" whose type, axis, effort
// limit and stops a test chooses.
#pragma once

#include <array>

#include "scene_builder.hpp"

namespace cubsim::test {

inline constexpr double kArm = 0.25;                      // m from the hinge to the arm's mass
inline constexpr double kMass = 1.0;                      // kg, a 3 cm solid sphere
inline constexpr double kBobInertia = 0.4 * 0.03 * 0.03;  // about its centre

struct ArmOptions {
  std::array<double, 3> axis{1, 0, 0};  // about x the arm lifts against gravity; about z not
  int32_t type = CUBSIM_JOINT_REVOLUTE;
  double effort = 10;
  bool limits = false;
  double lower = 0, upper = 0;
};

// The arm starts horizontal along +y from a hinge at (0, 0, 1).
inline SceneBuilder arm_scene(const ArmOptions& options) {
  SceneBuilder builder;
  LinkSpec arm;
  arm.model = "arm";
  arm.link = "forearm";
  arm.pose = at(0, 0, 1);
  arm.mass = kMass;
  arm.com = {0, kArm, 0};
  arm.inertia = {kBobInertia, 0, 0, kBobInertia, 0, kBobInertia};
  Shape hand = sphere(0.03);
  hand.pose = at(0, kArm, 0);
  arm.shapes = {hand};
  JointSpec joint;
  joint.model = "arm";
  joint.name = "elbow";
  joint.type = options.type;
  joint.child = builder.link(arm);
  joint.anchor = {0, 0, 1};
  joint.axis = options.axis;
  joint.effort = options.effort;
  joint.has_limits = options.limits;
  joint.lower = options.lower;
  joint.upper = options.upper;
  builder.joint(joint);
  return builder;
}

}  // namespace cubsim::test
