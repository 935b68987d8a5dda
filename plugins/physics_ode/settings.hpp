// The backend's parameters, as the world file's <physics> element sets them.
#pragma once

#include <cubsim/plugin.hpp>
#include <string>
#include <vector>

namespace cubsim::ode {

// Position mode is a PID whose output is the velocity the hinge motor is asked to reach.
struct PidGains {
  double kp = 20.0;  // 1/s
  double ki = 1.0;   // 1/s^2
  double kd = 0.0;   // dimensionless
};

// An entry of a "PATTERN=VALUE ..." joint parameter (`armature`, `effort_limits`).
struct JointRule {
  std::string pattern;  // scene joint names "<robot>/<joint>", '*' = any run of characters
  double value = 0;     // armature: kg m^2 about the hinge axis; effort_limits: N m or N
};

struct Settings {
  double step = 0.001;  // the host's physics step, s
  int substeps = 1;
  // ODE steps per physics step while no robot link touches or nears a world object (below
  // substeps: a coarser step in free space, the fine one for contact; see SubstepPlan).
  int free_substeps = 1;
  double free_margin = 0.01;  // m between bounding boxes that still needs the fine step
  double free_hold = 0.05;    // s the fine step lasts after the last touch or approach
  double free_speed = 0.02;   // m/s: a world object faster than this keeps the fine step
  bool quickstep = true;      // false: dWorldStep, the full (slow, exact) solver
  int iterations = 50;        // QuickStep iterations
  // QuickStep iterations for islands in which no robot link touches a world object (an arm in
  // free space, the head, objects resting alone); equal to iterations = one count for all.
  int untouched_iterations = 50;
  // ... and for islands without a robot link (objects resting or sliding on their own).
  int object_iterations = 50;
  // m: a robot link this close to a world object (bounding boxes) counts as touching it.
  double touch_margin = 0.0;
  // Joint-name patterns whose links' islands are always solved with `iterations`.
  std::vector<std::string> full_iterations;
  // Joint-name patterns whose links' islands ODE's direct solver (dWorldStep) steps exactly.
  std::vector<std::string> direct_joints;
  // Writes solver_rows.csv (rows and islands every 10 ms) into the run's output folder.
  bool solver_log = false;
  // QuickStep's successive over-relaxation factor; 1.3 is ODE's own default.
  double sor_w = 1.3;
  // ... for touched islands only (a hand holding an object): a grasp converges in fewer
  // iterations over-relaxed more, where an arm in free space would overshoot its reach.
  double touched_sor_w = 1.3;
  double erp = 0.2;
  double cfm = 1e-5;
  // s: the ODE step at which erp, cfm and soft_cfm hold as given; steps of another length get the
  // ERP and CFM of the same stiffness and damping (StepSoftness). 0: as given at every step.
  double reference_step = 0.0;
  double mu = 0.8;  // default Coulomb friction coefficient
  double bounce = 0.0;
  double surface_layer = 0.001;  // m of allowed penetration
  double soft_cfm = 0.0;         // contact softness; 0 = rigid contacts
  // Rolling resistance of world objects' spheres and cylinders (m): a contact resists their
  // rolling with a torque of at most rolling_friction x the normal force, their spinning about
  // the normal with spinning_friction x the normal force. 0 = off (ODE's default: they roll on).
  double rolling_friction = 0.0;
  double spinning_friction = 0.0;
  // Objects at rest (ODE's auto-disable): a world object slower than both thresholds for
  // auto_disable_time is no longer integrated until something touches or moves it.
  bool auto_disable = false;
  double auto_disable_linear = 0.005;  // m/s
  double auto_disable_angular = 0.05;  // rad/s
  double auto_disable_time = 0.2;      // s
  int max_contacts = 8;                // per geom pair
  double max_speed = 100.0;            // m/s; faster means the simulation blew up
  PidGains position_gains;
  bool self_collision = false;      // links of one robot collide with each other
  bool hold_initial = false;        // joints start in position mode at their initial position
  std::vector<std::string> freeze;  // joint name patterns whose links become static
  std::vector<JointRule> armature;  // in order: the first rule matching a hinge applies
  // Replace the robot file's effort limits (the motors' torque or force) of matching joints;
  // the first matching rule applies.
  std::vector<JointRule> effort_limits;
  // self_collide "A | B": links of one robot matching A collide with those matching B (body
  // name patterns, e.g. the hands against the torso), even with self_collision off.
  std::vector<std::string> self_collide_a, self_collide_b;
};

// Reads and validates every parameter; throws naming the parameter and its allowed values.
Settings read_settings(Plugin& plugin);

}  // namespace cubsim::ode
