// Effort limits set in the world instead of the robot file: the most torque (hinge) or force
// (slider) each matching joint's motor may apply. A robot file's limits are often a
// manufacturer's peak figure or a guess; a world that knows its task (a child-sized hand
// closing on a 50 g ball) states what its motors really give, and the grasp it simulates is
// then as soft as that hand's: the fingers squeeze with newtons instead of a hundred.
#pragma once

#include <vector>

#include "joint_set.hpp"

namespace cubsim::ode {

// Sets the limit of every moving joint a rule matches (the first matching rule wins). Throws
// naming a pattern that matches no moving joint.
void apply_effort_limits(const std::vector<JointRule>& rules, JointSet& joints);

}  // namespace cubsim::ode
