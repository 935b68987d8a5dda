// One ODE world, its collision spaces and its contact joint group, with the library's
// reference-counted initialisation so that several backends can live in one process.
//
// Two spaces: the moving geoms, collided with each other, and the static ones (tables, the
// ground, frozen links), collided only with the moving geoms — static pairs never touch, and
// the frozen robot's many overlapping links made them most of the broad phase's pairs.
#pragma once

#include <ode/ode.h>

#include "settings.hpp"

namespace cubsim::ode {

class OdeWorld {
 public:
  OdeWorld(const Settings& settings, const double gravity[3]);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }  // the moving geoms
  dSpaceID static_space() const { return static_space_; }
  dJointGroupID contact_group() const { return contacts_; }

  // One solver step of dt seconds (QuickStep with its configured iterations, or these).
  void step(double dt);
  void step(double dt, int iterations);
  // ... with QuickStep's over-relaxation sor_w for this step only.
  void step(double dt, int iterations, double sor_w);
  // One step of dt by ODE's direct solver (dWorldStep), whatever the configured solver.
  void step_direct(double dt);
  void clear_contacts() { dJointGroupEmpty(contacts_); }

  // QuickStep shuffles its constraint rows with ODE's process-wide random generator; each
  // world keeps its own seed so that interleaved worlds stay deterministic and restorable.
  unsigned long random_seed() const { return random_seed_; }
  void set_random_seed(unsigned long seed) { random_seed_ = seed; }

 private:
  bool quickstep_;
  int iterations_;          // the configured count
  int current_iterations_;  // what ODE was last told
  double sor_w_;            // the configured over-relaxation
  double current_sor_w_;    // what ODE was last told
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dSpaceID static_space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  unsigned long random_seed_ = 0;

  void run(int (*stepper)(dWorldID, dReal), double dt);
};

}  // namespace cubsim::ode
