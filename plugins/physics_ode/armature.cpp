#include "armature.hpp"

#include <cmath>
#include <stdexcept>

#include "freeze_plan.hpp"

namespace cubsim::ode {
namespace {

// Adds `inertia` about the world axis `axis` to the body's rotational inertia (ODE keeps it
// about the com in body coordinates).
void add_axial_inertia(dBodyID body, const dVector3 axis, double inertia) {
  const dReal* r = dBodyGetRotation(body);  // 3x4, row-major: world = R * body
  double local[3];
  for (int c = 0; c < 3; ++c) local[c] = r[c] * axis[0] + r[4 + c] * axis[1] + r[8 + c] * axis[2];
  dMass mass;
  dBodyGetMass(body, &mass);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mass.I[i * 4 + j] += inertia * local[i] * local[j];
  dBodySetMass(body, &mass);
}

}  // namespace

void apply_armature(const std::vector<JointRule>& rules, const JointSet& joints) {
  std::vector<bool> used(rules.size(), false);
  for (size_t j = 0; j < joints.size(); ++j) {
    const JointRecord& joint = joints[j];
    if (!joint.joint || dJointGetType(joint.joint) != dJointTypeHinge) continue;
    bool applied = false;
    for (size_t r = 0; r < rules.size(); ++r) {
      if (!matches_glob(rules[r].pattern, joint.name)) continue;
      used[r] = true;
      if (applied) continue;
      applied = true;
      dVector3 axis;
      dJointGetHingeAxis(joint.joint, axis);
      add_axial_inertia(dJointGetBody(joint.joint, 0), axis, rules[r].value);
    }
  }
  for (size_t r = 0; r < rules.size(); ++r)
    if (!used[r])
      throw std::invalid_argument("physics_ode: parameter 'armature' pattern '" + rules[r].pattern +
                                  "' matches no moving hinge; joints are named <robot>/<joint>, "
                                  "e.g. icub/r_index_1 (frozen joints have no armature)");
}

}  // namespace cubsim::ode
