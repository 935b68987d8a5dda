#include "ode_world.hpp"

#include <stdexcept>

namespace cubsim::ode {

OdeWorld::OdeWorld(const Settings& settings, const double gravity[3])
    : quickstep_(settings.quickstep), iterations_(settings.iterations) {
  // dInitODE2 and dCloseODE are counted by ODE: every instance takes and releases one count.
  if (dInitODE2(0) == 0) throw std::runtime_error("physics_ode: ODE failed to initialise");
  dAllocateODEDataForThread(dAllocateMaskAll);
  world_ = dWorldCreate();
  space_ = dHashSpaceCreate(nullptr);
  static_space_ = dHashSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  dWorldSetGravity(world_, gravity[0], gravity[1], gravity[2]);
  dWorldSetERP(world_, settings.erp);
  dWorldSetCFM(world_, settings.cfm);
  dWorldSetContactSurfaceLayer(world_, settings.surface_layer);
  dWorldSetQuickStepNumIterations(world_, settings.iterations);
  current_iterations_ = settings.iterations;
  dWorldSetQuickStepW(world_, settings.sor_w);
  sor_w_ = current_sor_w_ = settings.sor_w;
  dWorldSetAutoDisableFlag(world_, 0);
}

OdeWorld::~OdeWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(static_space_);
  dSpaceDestroy(space_);
  dWorldDestroy(world_);
  dCloseODE();
}

void OdeWorld::step(double dt) {
  step(dt, iterations_);
}

void OdeWorld::step(double dt, int iterations) {
  step(dt, iterations, sor_w_);
}

void OdeWorld::step(double dt, int iterations, double sor_w) {
  if (sor_w != current_sor_w_) {
    dWorldSetQuickStepW(world_, sor_w);
    current_sor_w_ = sor_w;
  }
  if (iterations != current_iterations_) {
    dWorldSetQuickStepNumIterations(world_, iterations);
    current_iterations_ = iterations;
  }
  run(quickstep_ ? dWorldQuickStep : dWorldStep, dt);
}

void OdeWorld::step_direct(double dt) {
  run(dWorldStep, dt);
}

void OdeWorld::run(int (*stepper)(dWorldID, dReal), double dt) {
  dRandSetSeed(random_seed_);
  const int ok = stepper(world_, dt);
  random_seed_ = dRandGetSeed();
  if (ok == 0) throw std::runtime_error("physics_ode: ODE ran out of memory for the step");
}

}  // namespace cubsim::ode
