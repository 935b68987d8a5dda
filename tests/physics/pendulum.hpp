// The physics tests' compound pendulum: a 1 kg bob 0.5 m below a hinge about x, released from a
// small angle, and its period measured from the zero crossings of the angle on /pendulum/state.
#pragma once

#include <cmath>
#include <vector>

#include "harness.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {

constexpr double kPendulumLength = 0.5;
constexpr double kPendulumMass = 1.0;
constexpr double kPendulumOwnInertia = 3.6e-4;  // about the com, the same about every axis
constexpr double kPendulumStart = 0.05;  // rad: the amplitude correction (1 + a^2/16) is 0.016 %

// `frame` is the arm's frame, at the hinge and already swung by kPendulumStart about x.
inline SceneBuilder pendulum_scene(const Pose& frame) {
  SceneBuilder builder;
  LinkSpec arm;
  arm.model = "pendulum";
  arm.link = "arm";
  arm.pose = frame;
  arm.mass = kPendulumMass;
  arm.com = {0, 0, -kPendulumLength};
  arm.inertia = {kPendulumOwnInertia, 0, 0, kPendulumOwnInertia, 0, kPendulumOwnInertia};
  Shape bob = sphere(0.01);
  bob.pose = at(0, 0, -kPendulumLength);
  arm.shapes = {bob};
  const int32_t body = builder.link(arm);
  JointSpec hinge;
  hinge.model = "pendulum";
  hinge.name = "hinge";
  hinge.child = body;
  hinge.anchor = {0, 0, 2.0};
  hinge.axis = {1, 0, 0};
  hinge.initial_position = kPendulumStart;
  builder.joint(hinge);
  return builder;
}

inline double pendulum_angle(const PhysicsHarness& harness) {
  return harness.latest<JointState>("/pendulum/state")->position.at(0);
}

// The times the hinge angle crosses zero until `until` s, each interpolated inside its step.
inline std::vector<double> zero_crossings(PhysicsHarness& harness, double until) {
  std::vector<double> crossings;
  double previous = pendulum_angle(harness);
  while (harness.time() < until) {
    harness.step();
    const double angle = pendulum_angle(harness);
    if ((previous > 0) != (angle > 0))
      crossings.push_back(harness.time() - harness.dt() * angle / (angle - previous));
    previous = angle;
  }
  return crossings;
}

// Two crossings per period; 0 when fewer than `fewest` crossings were seen.
inline double period_from(const std::vector<double>& crossings, size_t fewest) {
  if (crossings.size() < fewest) return 0;
  return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

}  // namespace cubsim::test
