// The scene's joints in ODE: hinges (revolute, continuous), sliders (prismatic) and fixed
// joints, with stops at their limits and a velocity motor each.
#pragma once

#include <string>
#include <vector>

#include "body_set.hpp"

namespace cubsim::ode {

struct JointRecord {
  std::string name;       // scene name "<robot>/<joint>"
  std::string urdf_name;  // the robot file's name for it
  std::string model;      // robot name
  int32_t type = CUBSIM_JOINT_FIXED;
  dJointID joint = nullptr;
  double initial = 0;       // scene position at which ODE's own angle is zero
  double effort_limit = 0;  // <= 0: unlimited
  double speed_limit = 0;   // <= 0: unlimited
  double damping = 0, friction = 0;
  dJointFeedback feedback{};
  double added_effort = 0;                          // torque or force added directly this ODE step
  Eigen::Vector3d lever = Eigen::Vector3d::Zero();  // anchor to child com, before the step
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();   // world axis, before the step
  double applied_effort = 0;  // motor + stops + added, measured after the step
  bool frozen = false;        // no ODE joint: its child is static (see freeze_plan.hpp)
  bool has_limits = false;
  double lower = 0, upper = 0;  // scene convention, when has_limits
};

class JointSet {
 public:
  // frozen: per scene joint, whether its child was merged into the static world (it then
  // stays at its initial position: velocity and effort 0, motor commands have no effect).
  JointSet(const cubsim_scene& scene, const std::vector<bool>& frozen, const BodySet& bodies,
           OdeWorld& world, Host& host);
  JointSet(const JointSet&) = delete;  // ODE keeps pointers to the feedback records
  JointSet& operator=(const JointSet&) = delete;

  size_t size() const { return joints_.size(); }
  const JointRecord& operator[](size_t i) const { return joints_[i]; }
  bool is_moving(size_t i) const { return joints_[i].type != CUBSIM_JOINT_FIXED; }
  bool is_frozen(size_t i) const { return joints_[i].frozen; }

  double position(size_t i) const;  // rad or m, in the scene's convention
  double velocity(size_t i) const;
  double effort(size_t i) const { return joints_[i].applied_effort; }

  // The motor drives the joint towards `speed` with at most `max_effort`; 0 switches it off.
  void set_motor(size_t i, double speed, double max_effort);
  // The most the joint's motor may apply from now on (N m or N); <= 0: unlimited.
  void set_effort_limit(size_t i, double limit) { joints_[i].effort_limit = limit; }
  // A torque (hinge) or force (slider) for the next ODE step only.
  void add_effort(size_t i, double effort);

  // The ERP and CFM of every moving hinge's and slider's stops (ODE gives them the world's
  // values when the joint is made).
  void set_stop_softness(double erp, double cfm);

  void begin_step();       // forget the efforts added for the previous ODE step
  void measure_efforts();  // after the ODE step, from the joint feedback

 private:
  void create(const cubsim_joint& j, bool frozen, const BodySet& bodies, OdeWorld& world,
              Host& host, JointRecord& record);
  void set_limits(const cubsim_joint& j, JointRecord& record, Host& host);

  std::vector<JointRecord> joints_;  // never resized after construction
};

}  // namespace cubsim::ode
