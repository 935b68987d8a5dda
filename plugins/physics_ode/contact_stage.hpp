// Collision detection and contact joints: Coulomb friction (ODE's friction pyramid with
// forces proportional to the normal force), bounce, soft CFM, and the normal force of every
// contact once the step has solved it.
//
// Surface rules: mu is the smaller of the two geoms' mu (the slipperier surface wins),
// bounce the larger of the two; a geom's value < 0 means the world's default. Rolling
// resistance (rolling_friction, spinning_friction) acts on world objects' spheres and
// cylinders against anything but a robot's links.
#pragma once

#include <set>
#include <utility>
#include <vector>

#include "body_set.hpp"

namespace cubsim::ode {

struct ContactRecord {
  dContact contact{};
  const GeomTag* a = nullptr;  // contact.geom.g1's tag
  const GeomTag* b = nullptr;
  double normal_force = 0;  // N, after the step
  int point = 0;            // its index among the contacts of its pair
};

class ContactStage {
 public:
  ContactStage(const Settings& settings, const double gravity[3], const cubsim_scene& scene);

  // Finds the contacts of this configuration without creating joints: the moving geoms with
  // each other and with the static ones.
  void collide(dSpaceID moving, dSpaceID fixed);
  // Turns them into contact joints for the next step, those with soft_cfm with this CFM (the
  // step's own: see StepSoftness).
  void create_joints(dWorldID world, dJointGroupID group, double soft_cfm);
  // After the step: the normal force of each contact and the total on each body.
  void measure_forces();

  const std::vector<ContactRecord>& contacts() const { return contacts_; }
  const std::vector<double>& body_normal_force() const { return body_force_; }

 private:
  static void near_callback(void* self, dGeomID g1, dGeomID g2);
  bool self_pair(const GeomTag& a, const GeomTag& b) const;
  void collide_pair(dGeomID g1, dGeomID g2);
  dSurfaceParameters surface(const GeomTag& a, const GeomTag& b) const;
  bool has_rolling_resistance(const GeomTag& a, const GeomTag& b) const;
  void add_rolling_resistance(dSurfaceParameters& s) const;
  void set_friction_direction(dContact& contact) const;
  Eigen::Vector3d rolling_axis(const dContactGeom& g, const Eigen::Vector3d& normal) const;

  Settings settings_;
  Eigen::Vector3d gravity_;
  std::vector<ContactRecord> contacts_;
  std::vector<dJointFeedback> feedback_;
  std::vector<dContactGeom> scratch_;
  std::vector<double> body_force_;
  std::set<std::pair<int32_t, int32_t>> joined_;  // (smaller, larger) scene body indices
};

}  // namespace cubsim::ode
