#include "joint_set.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cubsim::ode {
namespace {

std::string text(const char* s) {
  return s ? s : "";
}

bool is_hinge(int32_t type) {
  return type == CUBSIM_JOINT_REVOLUTE || type == CUBSIM_JOINT_CONTINUOUS;
}

void check_joint(const cubsim_joint& j, bool frozen, const BodySet& bodies) {
  const std::string name = text(j.name);
  if (j.type < CUBSIM_JOINT_REVOLUTE || j.type > CUBSIM_JOINT_FIXED)
    throw std::invalid_argument("physics_ode: joint '" + name + "' has unknown type " +
                                std::to_string(j.type));
  const auto count = static_cast<int32_t>(bodies.size());
  if (j.child < 0 || j.child >= count || j.parent < -1 || j.parent >= count)
    throw std::invalid_argument("physics_ode: joint '" + name + "' connects bodies " +
                                std::to_string(j.parent) + " and " + std::to_string(j.child) +
                                ", but the scene has " + std::to_string(count));
  if (!frozen && bodies.ode_body(j.child) == nullptr)
    throw std::invalid_argument("physics_ode: joint '" + name + "' moves body '" +
                                bodies[static_cast<size_t>(j.child)].name +
                                "', which is static; a joint's child must be dynamic");
  const Eigen::Vector3d axis(j.axis[0], j.axis[1], j.axis[2]);
  const Eigen::Vector3d anchor(j.anchor[0], j.anchor[1], j.anchor[2]);
  if (!anchor.allFinite() || !axis.allFinite() ||
      (j.type != CUBSIM_JOINT_FIXED && axis.norm() < 1e-9))
    throw std::invalid_argument("physics_ode: joint '" + name +
                                "' has a non-finite anchor or a zero axis; fix its origin/axis");
}

// A parameter of the joint's one axis (motor, stops), whether it is a hinge or a slider; fixed
// joints have none.
void set_axis_param(const JointRecord& r, int param, double value) {
  if (is_hinge(r.type))
    dJointSetHingeParam(r.joint, param, value);
  else if (r.type == CUBSIM_JOINT_PRISMATIC)
    dJointSetSliderParam(r.joint, param, value);
}

}  // namespace

JointSet::JointSet(const cubsim_scene& scene, const std::vector<bool>& frozen,
                   const BodySet& bodies, OdeWorld& world, Host& host)
    : joints_(scene.joint_count) {
  for (uint32_t i = 0; i < scene.joint_count; ++i)
    create(scene.joints[i], frozen[i], bodies, world, host, joints_[i]);
}

void JointSet::create(const cubsim_joint& j, bool frozen, const BodySet& bodies, OdeWorld& world,
                      Host& host, JointRecord& record) {
  check_joint(j, frozen, bodies);
  record.name = text(j.name);
  record.urdf_name = text(j.joint);
  record.model = text(j.model);
  record.type = j.type;
  record.initial = std::isfinite(j.initial_position) ? j.initial_position : 0.0;
  record.effort_limit = j.effort;
  record.speed_limit = j.velocity;
  record.damping = std::max(0.0, j.damping);
  record.friction = std::max(0.0, j.friction);
  record.frozen = frozen;
  if (frozen) return;
  // Child first: ODE's angle and rate are then those of the child relative to the parent.
  dBodyID child = bodies.ode_body(j.child);
  dBodyID parent = bodies.ode_body(j.parent);
  const Eigen::Vector3d axis = Eigen::Vector3d(j.axis[0], j.axis[1], j.axis[2]).normalized();
  if (is_hinge(j.type)) {
    record.joint = dJointCreateHinge(world.world(), nullptr);
    dJointAttach(record.joint, child, parent);
    dJointSetHingeAnchor(record.joint, j.anchor[0], j.anchor[1], j.anchor[2]);
    dJointSetHingeAxis(record.joint, axis.x(), axis.y(), axis.z());
  } else if (j.type == CUBSIM_JOINT_PRISMATIC) {
    record.joint = dJointCreateSlider(world.world(), nullptr);
    dJointAttach(record.joint, child, parent);
    dJointSetSliderAxis(record.joint, axis.x(), axis.y(), axis.z());
  } else {
    record.joint = dJointCreateFixed(world.world(), nullptr);
    dJointAttach(record.joint, child, parent);
    dJointSetFixed(record.joint);
    return;
  }
  dJointSetFeedback(record.joint, &record.feedback);
  // A rigid motor row: with the world's CFM a held joint would creep by CFM * force / step.
  if (j.type == CUBSIM_JOINT_PRISMATIC)
    dJointSetSliderParam(record.joint, dParamCFM, 0.0);
  else
    dJointSetHingeParam(record.joint, dParamCFM, 0.0);
  set_limits(j, record, host);
}

void JointSet::set_limits(const cubsim_joint& j, JointRecord& record, Host& host) {
  if (!j.has_limits || j.type == CUBSIM_JOINT_CONTINUOUS) return;
  if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper)
    throw std::invalid_argument("physics_ode: joint '" + record.name +
                                "' has limits that are not finite or lower > upper");
  record.has_limits = true;
  record.lower = j.lower;
  record.upper = j.upper;
  double lo = j.lower - record.initial, hi = j.upper - record.initial;
  if (j.type == CUBSIM_JOINT_PRISMATIC) {
    dJointSetSliderParam(record.joint, dParamLoStop, lo);
    dJointSetSliderParam(record.joint, dParamHiStop, hi);
    return;
  }
  // ODE honours hinge stops only within (-pi, pi) of the angle at which the joint was built.
  const double reach = std::numbers::pi - 1e-6;
  if (lo < -reach || hi > reach) {
    host.warn("physics_ode: joint '" + record.name +
              "' has limits wider than +-pi around its initial position; they are clipped");
    lo = std::max(lo, -reach);
    hi = std::min(hi, reach);
  }
  dJointSetHingeParam(record.joint, dParamLoStop, lo);
  dJointSetHingeParam(record.joint, dParamHiStop, hi);
}

double JointSet::position(size_t i) const {
  const JointRecord& r = joints_[i];
  if (r.frozen) return r.type == CUBSIM_JOINT_FIXED ? 0 : r.initial;
  if (is_hinge(r.type)) return dJointGetHingeAngle(r.joint) + r.initial;
  if (r.type == CUBSIM_JOINT_PRISMATIC) return dJointGetSliderPosition(r.joint) + r.initial;
  return 0;
}

double JointSet::velocity(size_t i) const {
  const JointRecord& r = joints_[i];
  if (r.frozen) return 0;
  if (is_hinge(r.type)) return dJointGetHingeAngleRate(r.joint);
  if (r.type == CUBSIM_JOINT_PRISMATIC) return dJointGetSliderPositionRate(r.joint);
  return 0;
}

void JointSet::set_motor(size_t i, double speed, double max_effort) {
  const JointRecord& r = joints_[i];
  if (r.frozen) return;
  set_axis_param(r, dParamVel, speed);
  set_axis_param(r, dParamFMax, max_effort);
}

void JointSet::add_effort(size_t i, double effort) {
  JointRecord& r = joints_[i];
  if (r.frozen) return;
  if (is_hinge(r.type))
    dJointAddHingeTorque(r.joint, effort);
  else if (r.type == CUBSIM_JOINT_PRISMATIC)
    dJointAddSliderForce(r.joint, effort);
  else
    return;
  r.added_effort += effort;
}

void JointSet::set_stop_softness(double erp, double cfm) {
  for (const JointRecord& r : joints_) {
    if (r.frozen || !r.joint) continue;
    set_axis_param(r, dParamStopERP, erp);
    set_axis_param(r, dParamStopCFM, cfm);
  }
}

void JointSet::begin_step() {
  for (JointRecord& r : joints_) {
    r.added_effort = 0;
    if (r.type == CUBSIM_JOINT_FIXED || r.frozen) continue;
    // The solver's forces belong to the configuration before the step.
    dVector3 axis, anchor;
    if (r.type == CUBSIM_JOINT_PRISMATIC) {
      dJointGetSliderAxis(r.joint, axis);
      r.axis = vector_of(axis);
      continue;
    }
    dJointGetHingeAxis(r.joint, axis);
    dJointGetHingeAnchor(r.joint, anchor);
    r.axis = vector_of(axis);
    r.lever = vector_of(dBodyGetPosition(dJointGetBody(r.joint, 0))) - vector_of(anchor);
  }
}

void JointSet::measure_efforts() {
  for (JointRecord& r : joints_) {
    if (r.type == CUBSIM_JOINT_FIXED || r.frozen) continue;
    const Eigen::Vector3d force = vector_of(r.feedback.f1);
    if (r.type == CUBSIM_JOINT_PRISMATIC) {
      r.applied_effort = force.dot(r.axis) + r.added_effort;
      continue;
    }
    // The joint's wrench on the child, as a moment about the anchor, projected on the axis:
    // what the motor and the stops applied (the hinge's own constraints have no such part).
    const Eigen::Vector3d moment = vector_of(r.feedback.t1) + r.lever.cross(force);
    r.applied_effort = moment.dot(r.axis) + r.added_effort;
  }
}

}  // namespace cubsim::ode
