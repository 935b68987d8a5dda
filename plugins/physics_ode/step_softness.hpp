// Constraint softness that does not change with the step. ODE's ERP e and CFM c are per-step
// numbers: at step h a row acts as a spring kp = e / (h c) and a damper kd = (1 - e) / c, so the
// same e and c at a coarser step make every joint and contact softer (a body resting on a
// contact sinks twice as deep at 2 ms as at 1 ms). With a reference step h0 the world's erp,
// cfm and soft_cfm are read as the values that hold at h0, and every ODE step of another length
// gets the ERP and CFM of the same spring and damper:
//   e' = r e / (r e + 1 - e),  c' = c / (r e + 1 - e),  r = h / h0.
// The forms need no kp or kd, so they hold for rigid rows (c = 0) too: there they keep the
// error's decay rate kp / kd = e / (h0 (1 - e)).
#pragma once

#include <vector>

#include "joint_set.hpp"

namespace cubsim::ode {

struct Softness {
  double erp = 0.2;
  double cfm = 1e-5;
};

// The ERP and CFM at `step` of the spring and damper that `reference` gives at reference_step.
Softness softness_at_step(const Softness& reference, double reference_step, double step);

// Gives the world (joints, and contacts without soft_cfm), the joints' stops and the contacts
// with soft_cfm the ERP and CFM of each ODE step's length, converting from reference_step; with
// reference_step 0 they keep the given values at every step (ODE's own behaviour).
class StepSoftness {
 public:
  StepSoftness(const Softness& world, double contact_cfm, double reference_step);

  // Before an ODE step of length h: updates the world and the joints' stops when h changed.
  void prepare(dWorldID world, JointSet& joints, double h);
  // The contacts' CFM (soft_cfm) for the step prepared last.
  double contact_cfm() const { return contact_cfm_; }
  bool converts() const { return reference_step_ > 0; }

 private:
  Softness world_;
  double reference_contact_cfm_;
  double reference_step_;
  double prepared_step_ = 0;  // 0: not yet prepared
  double contact_cfm_;
};

}  // namespace cubsim::ode
