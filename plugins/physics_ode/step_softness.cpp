#include "step_softness.hpp"

#include <cmath>

namespace cubsim::ode {

Softness softness_at_step(const Softness& reference, double reference_step, double step) {
  const double r = step / reference_step;
  // A tick divided into substeps (0.01 / 10) misses the reference by an ulp: that is the
  // reference step, and its run stays the same to the bit as one without the conversion.
  if (std::abs(r - 1.0) < 1e-9) return reference;
  const double e = reference.erp;
  // h kp + kd in units of 1 / c: never 0 for r > 0 and e in [0, 1].
  const double scale = r * e + 1.0 - e;
  return {r * e / scale, reference.cfm / scale};
}

StepSoftness::StepSoftness(const Softness& world, double contact_cfm, double reference_step)
    : world_(world),
      reference_contact_cfm_(contact_cfm),
      reference_step_(reference_step),
      contact_cfm_(contact_cfm) {}

void StepSoftness::prepare(dWorldID world, JointSet& joints, double h) {
  if (!converts() || h == prepared_step_) return;
  prepared_step_ = h;
  const Softness rows = softness_at_step(world_, reference_step_, h);
  dWorldSetERP(world, rows.erp);
  dWorldSetCFM(world, rows.cfm);
  // ODE copies the world's values into each joint's stops when the joint is made.
  joints.set_stop_softness(rows.erp, rows.cfm);
  contact_cfm_ = softness_at_step({world_.erp, reference_contact_cfm_}, reference_step_, h).cfm;
}

}  // namespace cubsim::ode
