// Links that never move, merged into the static world: the children of the joints the
// `freeze` parameter names (e.g. a fixed-base robot's root and legs, held at home in every
// table world). A frozen link becomes static geometry at its initial pose, so the solver
// neither integrates it nor solves its joint: the same simulation for every other body, with
// fewer rows for QuickStep.
#pragma once

#include <cubsim/cubsim.h>

#include <string>
#include <vector>

namespace cubsim::ode {

struct FreezePlan {
  std::vector<bool> static_body;   // per scene body: static in the scene or frozen
  std::vector<bool> frozen_joint;  // per scene joint
};

// patterns: scene joint names ("<robot>/<joint>"), '*' matching any run of characters.
// Throws naming the pattern when one matches no joint, or a matched joint whose parent still
// moves (freeze the joints between it and the world too).
FreezePlan plan_freeze(const cubsim_scene& scene, const std::vector<std::string>& patterns);

bool matches_glob(const std::string& pattern, const std::string& text);

}  // namespace cubsim::ode
