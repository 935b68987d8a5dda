// The baseline of the host-overhead benchmark: a world's objects stepped by ODE directly, with
// the same solver, contact model and settings as plugins/physics_ode, and no host around it.
#pragma once

#include <cubsim/cubsim.h>

#include <cstdint>

namespace cubsim::bench {

struct BareSettings {
  int iterations = 50;
  double erp = 0.2, cfm = 1e-5, mu = 0.8, surface_layer = 0.001;
  int max_contacts = 8;
};

class BareOde {
 public:
  BareOde(const cubsim_scene& scene, const BareSettings& settings);
  ~BareOde();
  BareOde(const BareOde&) = delete;
  BareOde& operator=(const BareOde&) = delete;

  void step(double dt);
  uint64_t contacts() const { return contacts_; }

  struct Impl;  // ODE handles; public so that ODE's C collision callback can reach it

 private:
  Impl* impl_;
  uint64_t contacts_ = 0;
};

}  // namespace cubsim::bench
