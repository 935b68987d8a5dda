#include "solver_islands.hpp"

#include <cmath>
#include <stdexcept>

#include "bounding_boxes.hpp"
#include "freeze_plan.hpp"

namespace cubsim::ode {
namespace {

bool is_hinge(int32_t type) {
  return type == CUBSIM_JOINT_REVOLUTE || type == CUBSIM_JOINT_CONTINUOUS;
}

// ODE's active stop: at or beyond either stop, when the stops are set.
bool at_stop(double position, double lo, double hi) {
  return lo <= hi && (position <= lo || position >= hi);
}

SolverRows contact_rows(const dContact& contact) {
  SolverRows rows;
  rows.contact = contact.surface.mu > 0 ? 3 : 1;
  if (contact.surface.mode & dContactRolling)
    for (double rho : {contact.surface.rho, contact.surface.rho2, contact.surface.rhoN})
      rows.rolling += rho > 0 ? 1 : 0;
  return rows;
}

}  // namespace

SolverIslands::SolverIslands(const cubsim_scene& scene, const BodySet& bodies,
                             const JointSet& joints, double touch_margin,
                             const std::vector<std::string>& full_iteration_joints,
                             const std::vector<std::string>& direct_joints)
    : bodies_(bodies),
      joints_(joints),
      touch_margin_(touch_margin),
      up_(bodies.size()),
      kind_(bodies.size()) {
  for (uint32_t j = 0; j < scene.joint_count; ++j) {
    parent_of_joint_.push_back(scene.joints[j].parent);
    child_of_joint_.push_back(scene.joints[j].child);
  }
  full_bodies_ = links_of(full_iteration_joints, "full_iterations");
  direct_bodies_ = links_of(direct_joints, "direct_joints");
  for (size_t i = 0; i < bodies.size(); ++i) {
    dBodyID body = bodies[i].body;
    if (body == nullptr) continue;
    dynamic_.push_back(static_cast<int32_t>(i));
    for (dGeomID g = dBodyGetFirstGeom(body); g != nullptr; g = dBodyGetNextGeom(g)) {
      if (bodies[i].is_object)
        object_geoms_.push_back(g);
      else
        link_geoms_.emplace_back(g, static_cast<int32_t>(i));
    }
  }
}

// The child links of the moving joints the patterns name; a pattern that names none is refused.
std::vector<int32_t> SolverIslands::links_of(const std::vector<std::string>& patterns,
                                             const char* parameter) const {
  std::vector<int32_t> links;
  for (const std::string& pattern : patterns) {
    bool used = false;
    for (size_t j = 0; j < joints_.size(); ++j) {
      if (!joints_[j].joint || !matches_glob(pattern, joints_[j].name)) continue;
      links.push_back(child_of_joint_[j]);
      used = true;
    }
    if (!used)
      throw std::invalid_argument(std::string("physics_ode: parameter '") + parameter + "': '" +
                                  pattern +
                                  "' matches no moving joint; joints are named <robot>/<joint>, "
                                  "e.g. icub/neck_*, and frozen ones have no solver rows");
  }
  return links;
}

// Bounding boxes (ODE's, fresh after collision) closer than the margin on every axis.
void SolverIslands::mark_near_links() {
  if (touch_margin_ <= 0) return;
  for (const auto& [link, body] : link_geoms_) {
    for (dGeomID object : object_geoms_) {
      if (boxes_within(link, object, touch_margin_)) {
        kind_[static_cast<size_t>(root(body))] = IslandKind::touched;
        break;
      }
    }
  }
}

int32_t SolverIslands::root(int32_t body) {
  while (up_[static_cast<size_t>(body)] != body) {
    auto& link = up_[static_cast<size_t>(body)];
    link = up_[static_cast<size_t>(link)];  // path halving
    body = link;
  }
  return body;
}

void SolverIslands::join(int32_t a, int32_t b) {
  a = root(a), b = root(b);
  if (a != b) up_[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
}

SolverRows SolverIslands::joint_rows(const JointRecord& joint) const {
  SolverRows rows;
  if (joint.type == CUBSIM_JOINT_FIXED) {
    rows.joint = 6;
    return rows;
  }
  rows.joint = 5;
  const bool hinge = is_hinge(joint.type);
  const double fmax = hinge ? dJointGetHingeParam(joint.joint, dParamFMax)
                            : dJointGetSliderParam(joint.joint, dParamFMax);
  const double lo = hinge ? dJointGetHingeParam(joint.joint, dParamLoStop)
                          : dJointGetSliderParam(joint.joint, dParamLoStop);
  const double hi = hinge ? dJointGetHingeParam(joint.joint, dParamHiStop)
                          : dJointGetSliderParam(joint.joint, dParamHiStop);
  const double position =
      hinge ? dJointGetHingeAngle(joint.joint) : dJointGetSliderPosition(joint.joint);
  rows.motor = (fmax > 0 || at_stop(position, lo, hi)) ? 1 : 0;
  return rows;
}

bool SolverIslands::is_dynamic(int32_t body) const {
  return body >= 0 && bodies_[static_cast<size_t>(body)].body != nullptr;
}

void SolverIslands::group(const std::vector<ContactRecord>& contacts) {
  link(contacts);
  classify(contacts);
  count_rows(contacts);
}

// ODE's islands: dynamic bodies joined by a joint or a contact.
void SolverIslands::link(const std::vector<ContactRecord>& contacts) {
  for (int32_t b : dynamic_) up_[static_cast<size_t>(b)] = b;
  for (size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].joint && is_dynamic(parent_of_joint_[j]) && is_dynamic(child_of_joint_[j]))
      join(parent_of_joint_[j], child_of_joint_[j]);
  for (const ContactRecord& c : contacts)
    if (is_dynamic(c.a->body) && is_dynamic(c.b->body)) join(c.a->body, c.b->body);
}

// A robot's island if it has a robot link; touched if one touches a world object, comes within
// the margin of one, or is named in full_iterations; direct if named in direct_joints.
void SolverIslands::classify(const std::vector<ContactRecord>& contacts) {
  for (int32_t b : dynamic_)
    if (root(b) == b) kind_[static_cast<size_t>(b)] = IslandKind::objects;
  for (int32_t b : dynamic_)
    if (!bodies_[static_cast<size_t>(b)].is_object)
      kind_[static_cast<size_t>(root(b))] = IslandKind::robot;
  for (const ContactRecord& c : contacts) {
    if (!is_dynamic(c.a->body) || !is_dynamic(c.b->body)) continue;
    const bool a_object = bodies_[static_cast<size_t>(c.a->body)].is_object;
    const bool b_object = bodies_[static_cast<size_t>(c.b->body)].is_object;
    if ((c.a->robot_link && b_object) || (c.b->robot_link && a_object))
      kind_[static_cast<size_t>(root(c.a->body))] = IslandKind::touched;
  }
  mark_near_links();
  for (int32_t b : full_bodies_) kind_[static_cast<size_t>(root(b))] = IslandKind::touched;
  for (int32_t b : direct_bodies_) kind_[static_cast<size_t>(root(b))] = IslandKind::direct;
  islands_.fill(0);
  for (int32_t b : dynamic_)
    if (root(b) == b) ++islands_[index(kind_[static_cast<size_t>(b)])];
}

void SolverIslands::count_rows(const std::vector<ContactRecord>& contacts) {
  rows_.fill(SolverRows{});
  for (size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].joint) rows_[index(kind_of(child_of_joint_[j]))] += joint_rows(joints_[j]);
  for (const ContactRecord& c : contacts) {
    const int32_t body = is_dynamic(c.a->body) ? c.a->body : c.b->body;
    rows_[index(kind_of(body))] += contact_rows(c.contact);
  }
}

void SolverIslands::step(OdeWorld& world, double dt, const IterationCounts& iterations,
                         const Relaxations& sor_w) {
  const auto solve = [&](size_t kind) {
    if (iterations[kind] == kDirectSolver)
      world.step_direct(dt);
    else
      world.step(dt, iterations[kind], sor_w[kind]);
  };
  const auto same_pass = [&](size_t a, size_t b) {
    return iterations[a] == iterations[b] &&
           (iterations[a] == kDirectSolver || sor_w[a] == sor_w[b]);
  };
  // One call per pass (count and relaxation) among the kinds present; kinds that share a pass
  // share the call.
  std::array<bool, kIslandKinds> solved{};
  int calls = 0;
  size_t single = 0;
  for (size_t k = 0; k < kIslandKinds; ++k)
    if (islands_[k] > 0 && (calls == 0 || !same_pass(k, single))) ++calls, single = k;
  if (calls <= 1) {
    solve(single);
    return;
  }
  for (size_t k = 0; k < kIslandKinds; ++k) {
    if (islands_[k] == 0 || solved[k]) continue;
    for (int32_t b : dynamic_) {
      if (same_pass(index(kind_of(b)), k))
        dBodyEnable(bodies_[static_cast<size_t>(b)].body);
      else
        dBodyDisable(bodies_[static_cast<size_t>(b)].body);
    }
    for (size_t other = k; other < kIslandKinds; ++other)
      if (same_pass(other, k)) solved[other] = true;
    solve(k);
  }
  for (int32_t b : dynamic_) dBodyEnable(bodies_[static_cast<size_t>(b)].body);
}

}  // namespace cubsim::ode
