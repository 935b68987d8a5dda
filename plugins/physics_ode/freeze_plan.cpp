#include "freeze_plan.hpp"

#include <stdexcept>

namespace cubsim::ode {
namespace {

std::string text(const char* s) {
  return s ? s : "";
}

bool matches_any(const std::vector<std::string>& patterns, const std::string& name) {
  for (const std::string& p : patterns)
    if (matches_glob(p, name)) return true;
  return false;
}

}  // namespace

bool matches_glob(const std::string& pattern, const std::string& text) {
  size_t p = 0, t = 0, star = std::string::npos, resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p, ++t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

FreezePlan plan_freeze(const cubsim_scene& scene, const std::vector<std::string>& patterns) {
  FreezePlan plan;
  plan.static_body.assign(scene.body_count, false);
  plan.frozen_joint.assign(scene.joint_count, false);
  for (uint32_t i = 0; i < scene.body_count; ++i) plan.static_body[i] = scene.bodies[i].is_static;
  if (patterns.empty()) return plan;
  for (const std::string& p : patterns) {
    bool used = false;
    for (uint32_t j = 0; j < scene.joint_count && !used; ++j)
      used = matches_glob(p, text(scene.joints[j].name));
    if (!used)
      throw std::invalid_argument("physics_ode: parameter 'freeze': '" + p +
                                  "' matches no joint; joints are named <robot>/<joint>, e.g. "
                                  "'icub/l_knee' or 'icub/*_hip_*' (see cubsim describe WORLD)");
  }
  // A joint freezes once its parent is static: repeat until nothing changes, whatever the order
  // of the joints in the scene.
  for (bool changed = true; changed;) {
    changed = false;
    for (uint32_t j = 0; j < scene.joint_count; ++j) {
      const cubsim_joint& joint = scene.joints[j];
      if (plan.frozen_joint[j] || !matches_any(patterns, text(joint.name))) continue;
      if (joint.child < 0 || static_cast<uint32_t>(joint.child) >= scene.body_count) continue;
      const bool parent_static =
          joint.parent < 0 || (static_cast<uint32_t>(joint.parent) < scene.body_count &&
                               plan.static_body[static_cast<size_t>(joint.parent)]);
      if (!parent_static) continue;
      plan.frozen_joint[j] = true;
      plan.static_body[static_cast<size_t>(joint.child)] = true;
      changed = true;
    }
  }
  for (uint32_t j = 0; j < scene.joint_count; ++j) {
    const cubsim_joint& joint = scene.joints[j];
    if (plan.frozen_joint[j] || !matches_any(patterns, text(joint.name))) continue;
    throw std::invalid_argument(
        "physics_ode: parameter 'freeze': joint '" + text(joint.name) +
        "' cannot be frozen because its parent link still moves; freeze every joint between it "
        "and the world too (for a fixed-base robot, start with '<robot>/world_fixed')");
  }
  return plan;
}

}  // namespace cubsim::ode
