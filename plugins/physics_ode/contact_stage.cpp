#include "contact_stage.hpp"

#include <algorithm>
#include <tuple>

namespace cubsim::ode {
namespace {

const GeomTag& tag_of(dGeomID geom) {
  return *static_cast<const GeomTag*>(dGeomGetData(geom));
}

double or_default(double value, double fallback) {
  return value < 0 ? fallback : value;
}

Eigen::Vector3d point_velocity(dBodyID body, const dReal* point) {
  if (body == nullptr) return Eigen::Vector3d::Zero();
  dVector3 v;
  dBodyGetPointVel(body, point[0], point[1], point[2], v);
  return vector_of(v);
}

Eigen::Vector3d angular_velocity(dBodyID body) {
  if (body == nullptr) return Eigen::Vector3d::Zero();
  return vector_of(dBodyGetAngularVel(body));
}

}  // namespace

ContactStage::ContactStage(const Settings& settings, const double gravity[3],
                           const cubsim_scene& scene)
    : settings_(settings),
      gravity_(gravity[0], gravity[1], gravity[2]),
      scratch_(static_cast<size_t>(settings.max_contacts)),
      body_force_(scene.body_count, 0.0) {
  // ODE knows joined bodies only while both move; a frozen (static) parent needs this list.
  for (uint32_t j = 0; j < scene.joint_count; ++j)
    joined_.emplace(std::minmax(scene.joints[j].parent, scene.joints[j].child));
}

void ContactStage::collide(dSpaceID moving, dSpaceID fixed) {
  contacts_.clear();
  dSpaceCollide(moving, this, &ContactStage::near_callback);
  if (dSpaceGetNumGeoms(fixed) > 0)
    for (int i = 0; i < dSpaceGetNumGeoms(moving); ++i)
      dSpaceCollide2(dSpaceGetGeom(moving, i), reinterpret_cast<dGeomID>(fixed), this,
                     &ContactStage::near_callback);
  // ODE reorders a space's geoms as they move, so the pairs arrive in an order that depends on
  // the history; the solver's result depends on the order of its rows.
  // Each pair collides once per step, so (pair, point) is a total order: std::sort needs no
  // temporary buffer, unlike stable_sort, and this runs every step.
  const auto before = [](const ContactRecord& x, const ContactRecord& y) {
    return std::tuple(x.a->order, x.b->order, x.point) <
           std::tuple(y.a->order, y.b->order, y.point);
  };
  // Between steps the order mostly holds: checking is cheaper than moving the records.
  if (!std::is_sorted(contacts_.begin(), contacts_.end(), before))
    std::sort(contacts_.begin(), contacts_.end(), before);
}

// A pair the self_collide parameter names: one link from each of its two lists, not joined.
bool ContactStage::self_pair(const GeomTag& a, const GeomTag& b) const {
  const bool named =
      ((a.self_side & 1) && (b.self_side & 2)) || ((a.self_side & 2) && (b.self_side & 1));
  return named && joined_.count(std::minmax(a.body, b.body)) == 0;
}

void ContactStage::near_callback(void* self, dGeomID g1, dGeomID g2) {
  static_cast<ContactStage*>(self)->collide_pair(g1, g2);
}

void ContactStage::collide_pair(dGeomID g1, dGeomID g2) {
  if (tag_of(g2).order < tag_of(g1).order) std::swap(g1, g2);  // one order for each pair
  const GeomTag& a = tag_of(g1);
  const GeomTag& b = tag_of(g2);
  dBodyID b1 = dGeomGetBody(g1);
  dBodyID b2 = dGeomGetBody(g2);
  if (b1 == nullptr && b2 == nullptr) return;  // static against static or the ground
  if (b1 == b2) return;
  if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
  if (!settings_.self_collision && a.model >= 0 && a.model == b.model && !self_pair(a, b)) return;
  const int n = dCollide(g1, g2, settings_.max_contacts, scratch_.data(), sizeof(dContactGeom));
  const dSurfaceParameters surface_parameters = surface(a, b);
  for (int i = 0; i < n; ++i) {
    ContactRecord record;
    record.contact.geom = scratch_[static_cast<size_t>(i)];
    record.contact.surface = surface_parameters;
    record.a = &a;
    record.b = &b;
    record.point = i;
    set_friction_direction(record.contact);
    contacts_.push_back(record);
  }
}

dSurfaceParameters ContactStage::surface(const GeomTag& a, const GeomTag& b) const {
  dSurfaceParameters s{};
  s.mode = dContactApprox1 | dContactFDir1;
  s.mu = std::min(or_default(a.mu, settings_.mu), or_default(b.mu, settings_.mu));
  const double bounce =
      std::max(or_default(a.bounce, settings_.bounce), or_default(b.bounce, settings_.bounce));
  if (bounce > 0) {
    s.mode |= dContactBounce;
    s.bounce = bounce;
    s.bounce_vel = 0.01;  // m/s: slower impacts do not bounce, so resting bodies settle
  }
  if (settings_.soft_cfm > 0) {
    s.mode |= dContactSoftCFM;
    s.soft_cfm = settings_.soft_cfm;
  }
  if (has_rolling_resistance(a, b)) add_rolling_resistance(s);
  return s;
}

// A rolling shape of a world object against anything but a robot: a ball on the table rolls
// to a stop, while the hand's contacts (grasping) stay as they were, and boxes, which do not
// roll, pay no extra solver rows.
bool ContactStage::has_rolling_resistance(const GeomTag& a, const GeomTag& b) const {
  if (settings_.rolling_friction <= 0 && settings_.spinning_friction <= 0) return false;
  return (a.rolls || b.rolls) && !a.robot_link && !b.robot_link;
}

// ODE's rolling friction: three angular rows on the bodies' relative angular velocity, about
// the two friction directions (rolling) and the normal (spinning), each bounded by its
// coefficient times the contact's normal force (dContactApprox1 includes the _N bit that makes
// them proportional). dContactAxisDep, which gives spinning its own coefficient, is the same
// bit as dContactMu2, so mu2 repeats mu. ODE counts a row for every coefficient >= 0 but fills
// only those > 0: an unused one is given as -1, which it counts as none.
void ContactStage::add_rolling_resistance(dSurfaceParameters& s) const {
  const auto row = [](double coefficient) { return coefficient > 0 ? coefficient : -1.0; };
  s.mode |= dContactRolling | dContactAxisDep;
  s.mu2 = s.mu;
  s.rho = s.rho2 = row(settings_.rolling_friction);
  s.rhoN = row(settings_.spinning_friction);
}

// The pyramid's first edge along the sliding direction makes kinetic friction isotropic;
// at rest, along the pull of gravity in the contact plane, where slipping would start.
void ContactStage::set_friction_direction(dContact& contact) const {
  const dContactGeom& g = contact.geom;
  const Eigen::Vector3d normal = vector_of(g.normal);
  const Eigen::Vector3d relative =
      point_velocity(dGeomGetBody(g.g1), g.pos) - point_velocity(dGeomGetBody(g.g2), g.pos);
  Eigen::Vector3d direction = relative - relative.dot(normal) * normal;
  if (direction.norm() < 1e-4) direction = gravity_ - gravity_.dot(normal) * normal;
  if (direction.norm() < 1e-9 && (contact.surface.mode & dContactRolling))
    direction = rolling_axis(g, normal);
  if (direction.norm() < 1e-9) {
    dVector3 p, q;
    dPlaneSpace(g.normal, p, q);
    direction = vector_of(p);
  }
  direction.normalize();
  for (int i = 0; i < 3; ++i) contact.fdir1[i] = direction[i];
}

// Rolling on a level surface: the first friction direction along the axis the bodies roll
// about, so that the rolling rows' box limits bound the torque along that axis by exactly
// rolling_friction x normal force, whichever way the ball rolls (a box on the diagonal of two
// fixed directions would allow sqrt 2 times more).
Eigen::Vector3d ContactStage::rolling_axis(const dContactGeom& g,
                                           const Eigen::Vector3d& normal) const {
  const Eigen::Vector3d spin =
      angular_velocity(dGeomGetBody(g.g1)) - angular_velocity(dGeomGetBody(g.g2));
  const Eigen::Vector3d axis = spin - spin.dot(normal) * normal;
  return axis.norm() < 1e-6 ? Eigen::Vector3d::Zero() : axis;
}

void ContactStage::create_joints(dWorldID world, dJointGroupID group, double soft_cfm) {
  feedback_.assign(contacts_.size(), dJointFeedback{});
  for (size_t i = 0; i < contacts_.size(); ++i) {
    dSurfaceParameters& surface = contacts_[i].contact.surface;
    if (surface.mode & dContactSoftCFM) surface.soft_cfm = soft_cfm;
    const dContactGeom& g = contacts_[i].contact.geom;
    dJointID joint = dJointCreateContact(world, group, &contacts_[i].contact);
    dJointAttach(joint, dGeomGetBody(g.g1), dGeomGetBody(g.g2));
    dJointSetFeedback(joint, &feedback_[i]);
  }
}

void ContactStage::measure_forces() {
  std::fill(body_force_.begin(), body_force_.end(), 0.0);
  for (size_t i = 0; i < contacts_.size(); ++i) {
    ContactRecord& record = contacts_[i];
    const Eigen::Vector3d normal = vector_of(record.contact.geom.normal);
    const bool first_moves = dGeomGetBody(record.contact.geom.g1) != nullptr;
    const Eigen::Vector3d force = vector_of(first_moves ? feedback_[i].f1 : feedback_[i].f2);
    record.normal_force = std::abs(force.dot(normal));
    for (const GeomTag* tag : {record.a, record.b})
      if (tag->body >= 0) body_force_[static_cast<size_t>(tag->body)] += record.normal_force;
  }
}

}  // namespace cubsim::ode
