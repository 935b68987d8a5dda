// Joint armature: the reflected inertia of a geared motor (rotor inertia x gear ratio squared).
// The iCub's joints are driven through ~100:1 harmonic drives and tendons, so a finger's motor
// side weighs more about its hinge than the phalanx itself. In maximal coordinates it is
// approximated by adding that inertia about the hinge axis to the child body: exact for a
// single hinge, and it also makes the solver's rows better conditioned (tiny links on a heavy
// chain are what slows QuickStep's Gauss-Seidel sweeps).
#pragma once

#include <string>
#include <vector>

#include "joint_set.hpp"

namespace cubsim::ode {

// Adds each rule's inertia to the child of every moving hinge it matches (the first matching
// rule wins). Throws naming a pattern that matches no moving hinge.
void apply_armature(const std::vector<JointRule>& rules, const JointSet& joints);

}  // namespace cubsim::ode
