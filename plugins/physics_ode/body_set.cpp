#include "body_set.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "freeze_plan.hpp"

namespace cubsim::ode {
namespace {

std::string text(const char* s) {
  return s ? s : "";
}

bool is_physical_inertia(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite() || inertia.diagonal().minCoeff() <= 0) return false;
  const Eigen::Vector3d d = inertia.diagonal();
  // The principal moments of a real body satisfy the triangle inequality.
  if (d.x() + d.y() < d.z() * (1 - 1e-9) || d.y() + d.z() < d.x() * (1 - 1e-9) ||
      d.x() + d.z() < d.y() * (1 - 1e-9))
    return false;
  return inertia.llt().info() == Eigen::Success;
}

Eigen::Matrix3d declared_inertia(const cubsim_body& b) {
  const double* i = b.inertia;  // ixx ixy ixz iyy iyz izz
  Eigen::Matrix3d m;
  m << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
  return m;
}

// The inertia of a uniform solid of the body's first geom, about the com.
Eigen::Matrix3d shape_inertia(const cubsim_body& b) {
  const double m = b.mass;
  for (uint32_t k = 0; k < b.geom_count; ++k) {
    const cubsim_geom& g = b.geoms[k];
    Eigen::Vector3d principal;
    if (g.shape == CUBSIM_SHAPE_BOX) {
      const double x = g.dims[0], y = g.dims[1], z = g.dims[2];
      principal = {m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12};
    } else if (g.shape == CUBSIM_SHAPE_SPHERE) {
      principal.setConstant(0.4 * m * g.dims[0] * g.dims[0]);
    } else if (g.shape == CUBSIM_SHAPE_CYLINDER) {
      const double r = g.dims[0], l = g.dims[1];
      const double side = m * (3 * r * r + l * l) / 12;
      principal = {side, side, 0.5 * m * r * r};
    } else {
      continue;
    }
    const Eigen::Matrix3d rotation = frame_of(g.pose).orientation.toRotationMatrix();
    return rotation * principal.asDiagonal() * rotation.transpose();
  }
  // No usable shape: a solid sphere of 5 cm radius.
  return Eigen::Matrix3d::Identity() * (0.4 * m * 0.05 * 0.05);
}

dMass mass_of(const cubsim_body& b, Host& host) {
  dMass mass;
  dMassSetZero(&mass);
  if (!(b.mass > 0)) {
    dMassSetParameters(&mass, kTinyMass, 0, 0, 0, kTinyInertia, kTinyInertia, kTinyInertia, 0, 0,
                       0);
    return mass;
  }
  Eigen::Matrix3d inertia = declared_inertia(b);
  if (!is_physical_inertia(inertia)) {
    if (!inertia.isZero())
      host.warn("physics_ode: body '" + text(b.name) +
                "' declares an inertia that is not physical (not positive definite or breaking "
                "the triangle inequality); using the inertia of its shape instead");
    inertia = shape_inertia(b);
  }
  dMassSetParameters(&mass, b.mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2),
                     inertia(0, 1), inertia(0, 2), inertia(1, 2));
  return mass;
}

void check_dims(const cubsim_body& b, const cubsim_geom& g) {
  const int used = g.shape == CUBSIM_SHAPE_BOX ? 3 : g.shape == CUBSIM_SHAPE_SPHERE ? 1 : 2;
  for (int i = 0; i < used; ++i)
    if (!std::isfinite(g.dims[i]) || g.dims[i] <= 0)
      throw std::invalid_argument("physics_ode: body '" + text(b.name) +
                                  "' has a geom with a size that is not a positive number; fix "
                                  "its size in the world or URDF file");
  if (!is_finite_pose(g.pose))
    throw std::invalid_argument("physics_ode: body '" + text(b.name) +
                                "' has a geom whose pose is not finite");
}

dGeomID create_geom(const cubsim_geom& g, dSpaceID space) {
  switch (g.shape) {
    case CUBSIM_SHAPE_BOX:
      return dCreateBox(space, g.dims[0], g.dims[1], g.dims[2]);
    case CUBSIM_SHAPE_SPHERE:
      return dCreateSphere(space, g.dims[0]);
    case CUBSIM_SHAPE_CYLINDER:
      return dCreateCylinder(space, g.dims[0], g.dims[1]);
    default:
      return nullptr;
  }
}

void place_static_geom(dGeomID geom, const Frame& world) {
  dGeomSetPosition(geom, world.position.x(), world.position.y(), world.position.z());
  dQuaternion q;
  to_ode(world.orientation, q);
  dGeomSetQuaternion(geom, q);
}

}  // namespace

BodySet::BodySet(const cubsim_scene& scene, const std::vector<bool>& static_body,
                 const Settings& settings, OdeWorld& world, Host& host) {
  bodies_.reserve(scene.body_count);
  const auto matches = [](const std::vector<std::string>& patterns, const char* name) {
    for (const std::string& p : patterns)
      if (matches_glob(p, text(name))) return true;
    return false;
  };
  for (uint32_t i = 0; i < scene.body_count; ++i) {
    const char* name = scene.bodies[i].name;
    self_side_ = static_cast<uint8_t>((matches(settings.self_collide_a, name) ? 1 : 0) |
                                      (matches(settings.self_collide_b, name) ? 2 : 0));
    add_body(scene.bodies[i], static_cast<int32_t>(i), static_body[i], settings, world, host);
  }
}

void BodySet::add_body(const cubsim_body& b, int32_t index, bool is_static,
                       const Settings& settings, OdeWorld& world, Host& host) {
  BodyRecord record;
  record.name = text(b.name);
  record.is_object = record.name == text(b.model) && record.name == text(b.link);
  const auto model = std::find(models_.begin(), models_.end(), text(b.model));
  record.model = static_cast<int32_t>(model - models_.begin());
  if (model == models_.end()) models_.push_back(text(b.model));
  if (!is_finite_pose(b.pose))
    throw std::invalid_argument("physics_ode: body '" + record.name +
                                "' has a pose that is not finite (NaN or infinite); fix its "
                                "xyz/rpy in the world or URDF file");
  const Frame frame = frame_of(b.pose);
  if (is_static) {
    record.static_frame = frame;
  } else {
    record.com = {b.com[0], b.com[1], b.com[2]};
    if (!record.com.allFinite())
      throw std::invalid_argument("physics_ode: body '" + record.name +
                                  "' has a centre of mass that is not finite");
    record.body = dBodyCreate(world.world());
    const Eigen::Vector3d at = frame.position + frame.orientation * record.com;
    dBodySetPosition(record.body, at.x(), at.y(), at.z());
    dQuaternion q;
    to_ode(frame.orientation, q);
    dBodySetQuaternion(record.body, q);
    const dMass mass = mass_of(b, host);
    dBodySetMass(record.body, &mass);
    if (record.is_object && settings.auto_disable) let_rest(record.body, settings);
  }
  add_geoms(b, index, record, record.body ? world.space() : world.static_space(), host);
  bodies_.push_back(std::move(record));
}

// Only world objects come to rest: a robot link held by its motors would stop answering
// commands. ODE wakes a resting body when a joint or contact links it to a moving one.
void BodySet::let_rest(dBodyID body, const Settings& settings) const {
  dBodySetAutoDisableFlag(body, 1);
  dBodySetAutoDisableLinearThreshold(body, settings.auto_disable_linear);
  dBodySetAutoDisableAngularThreshold(body, settings.auto_disable_angular);
  dBodySetAutoDisableAverageSamplesCount(body, 1);
  dBodySetAutoDisableSteps(
      body, std::max(1, static_cast<int>(std::ceil(settings.auto_disable_time * settings.substeps /
                                                   settings.step))));
  dBodySetAutoDisableTime(body, 0);
}

void BodySet::add_geoms(const cubsim_body& b, int32_t index, BodyRecord& record, dSpaceID space,
                        Host& host) {
  for (uint32_t k = 0; k < b.geom_count; ++k) {
    const cubsim_geom& g = b.geoms[k];
    if (!g.collides) continue;
    if (g.shape == CUBSIM_SHAPE_MESH) {
      host.warn("physics_ode: body '" + record.name + "' has a mesh collision geom (" +
                text(g.mesh_uri) +
                ") that ODE does not collide here; give the link a box, sphere or cylinder "
                "collision to make it touch things");
      continue;
    }
    check_dims(b, g);
    dGeomID geom = create_geom(g, space);
    if (geom == nullptr)
      throw std::invalid_argument("physics_ode: body '" + record.name +
                                  "' has a geom of unknown shape " + std::to_string(g.shape));
    const bool round = g.shape == CUBSIM_SHAPE_SPHERE || g.shape == CUBSIM_SHAPE_CYLINDER;
    tags_.push_back({index, record.model, g.mu, g.bounce, static_cast<uint32_t>(tags_.size()),
                     self_side_, !record.is_object, record.is_object && round});
    dGeomSetData(geom, &tags_.back());
    const Frame local = frame_of(g.pose);
    if (record.body == nullptr) {
      record.static_geoms.emplace_back(geom, local);
      place_static_geom(geom, compose(record.static_frame, local));
      continue;
    }
    dGeomSetBody(geom, record.body);
    const Eigen::Vector3d offset = local.position - record.com;
    dGeomSetOffsetPosition(geom, offset.x(), offset.y(), offset.z());
    dQuaternion q;
    to_ode(local.orientation, q);
    dGeomSetOffsetQuaternion(geom, q);
  }
}

void BodySet::add_ground_plane(dSpaceID space) {
  dGeomID ground = dCreatePlane(space, 0, 0, 1, 0);
  tags_.push_back({-1, -1, -1, -1, static_cast<uint32_t>(tags_.size())});
  dGeomSetData(ground, &tags_.back());
}

const BodyRecord& BodySet::checked(int32_t index) const {
  if (index < 0 || static_cast<size_t>(index) >= bodies_.size())
    throw std::out_of_range("physics_ode: no body " + std::to_string(index) + " (the scene has " +
                            std::to_string(bodies_.size()) + ")");
  return bodies_[static_cast<size_t>(index)];
}

dBodyID BodySet::ode_body(int32_t index) const {
  if (index < 0) return nullptr;
  return checked(index).body;
}

Frame BodySet::frame(int32_t index) const {
  const BodyRecord& r = checked(index);
  if (r.body == nullptr) return r.static_frame;
  Frame f;
  f.orientation = quaternion_of(dBodyGetQuaternion(r.body));
  f.position = vector_of(dBodyGetPosition(r.body)) - f.orientation * r.com;
  return f;
}

void BodySet::set_frame(int32_t index, const Frame& frame) {
  const BodyRecord& r = checked(index);
  BodyRecord& record = bodies_[static_cast<size_t>(index)];
  if (r.body == nullptr) {
    record.static_frame = frame;
    for (const auto& [geom, local] : record.static_geoms)
      place_static_geom(geom, compose(frame, local));
    return;
  }
  const Eigen::Vector3d at = frame.position + frame.orientation * r.com;
  dBodySetPosition(r.body, at.x(), at.y(), at.z());
  dQuaternion q;
  to_ode(frame.orientation, q);
  dBodySetQuaternion(r.body, q);
  dBodySetLinearVel(r.body, 0, 0, 0);
  dBodySetAngularVel(r.body, 0, 0, 0);
  dBodyEnable(r.body);  // placed in the air, it must fall
}

void BodySet::velocity(int32_t index, double linear[3], double angular[3]) const {
  const BodyRecord& r = checked(index);
  for (int i = 0; i < 3; ++i) linear[i] = angular[i] = 0;
  if (r.body == nullptr) return;
  // The body frame's origin moves with the com plus the rotation's contribution.
  const Eigen::Vector3d origin = frame(index).position;
  dVector3 v;
  dBodyGetPointVel(r.body, origin.x(), origin.y(), origin.z(), v);
  const dReal* w = dBodyGetAngularVel(r.body);
  for (int i = 0; i < 3; ++i) linear[i] = v[i], angular[i] = w[i];
}

void BodySet::check_motion(double sim_time, double max_speed) const {
  for (const BodyRecord& r : bodies_) {
    if (r.body == nullptr) continue;
    const Eigen::Vector3d position = vector_of(dBodyGetPosition(r.body));
    const Eigen::Vector3d linear = vector_of(dBodyGetLinearVel(r.body));
    const Eigen::Vector3d angular = vector_of(dBodyGetAngularVel(r.body));
    const double speed = linear.norm();
    if (position.allFinite() && angular.allFinite() && std::isfinite(speed) && speed <= max_speed)
      continue;
    std::ostringstream message;
    message.precision(3);
    message << "physics blew up: body '" << r.name << "' ";
    if (!position.allFinite() || !angular.allFinite() || !std::isfinite(speed))
      message << "has a non-finite state (NaN)";
    else
      message << "has speed " << speed << " m/s (max_speed " << max_speed << ")";
    message.precision(6);
    message << " at t = " << sim_time << " s; reduce the step or raise cfm";
    throw std::runtime_error(message.str());
  }
}

namespace {

bool is_kept(dBodyID body, const dQuaternion q) {
  dBodySetQuaternion(body, q);
  return std::equal(q, q + 4, dBodyGetQuaternion(body));
}

// Finds an orientation within a few units in the last place that ODE's normalisation keeps
// as it is (its squared norm is exactly 1), by nudging the quaternion's components.
void settle_orientation(dBodyID body) {
  dQuaternion start;
  std::copy_n(dBodyGetQuaternion(body), 4, start);
  if (is_kept(body, start)) return;
  for (int component = 0; component < 4; ++component) {
    for (int nudge = 1; nudge <= 16; ++nudge) {
      for (const double towards : {-1.0, 1.0}) {
        dQuaternion q;
        std::copy_n(start, 4, q);
        for (int k = 0; k < nudge; ++k) q[component] = std::nextafter(q[component], towards * 2);
        if (is_kept(body, q)) return;
      }
    }
  }
  dBodySetQuaternion(body, start);  // no exact fixed point nearby: keep ODE's own
}

}  // namespace

void BodySet::save(StateWriter& out) {
  for (const BodyRecord& r : bodies_)
    if (r.body != nullptr) settle_orientation(r.body);
  out.put(static_cast<uint64_t>(bodies_.size()));
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const BodyRecord& r = bodies_[i];
    out.put(static_cast<uint8_t>(r.body != nullptr));
    if (r.body == nullptr) {
      double pose[CUBSIM_POSE_SIZE];
      write_pose(r.static_frame, pose);
      for (double v : pose) out.put(v);
      continue;
    }
    for (const dReal* source :
         {dBodyGetPosition(r.body), dBodyGetLinearVel(r.body), dBodyGetAngularVel(r.body)})
      for (int k = 0; k < 3; ++k) out.put(static_cast<double>(source[k]));
    const dReal* q = dBodyGetQuaternion(r.body);
    for (int k = 0; k < 4; ++k) out.put(static_cast<double>(q[k]));
  }
}

void BodySet::load(StateReader& in) {
  const auto count = in.get<uint64_t>();
  if (count != bodies_.size())
    throw std::runtime_error("physics_ode: the state holds " + std::to_string(count) +
                             " bodies but this scene has " + std::to_string(bodies_.size()) +
                             "; it was saved from another world");
  for (size_t i = 0; i < bodies_.size(); ++i) {
    BodyRecord& r = bodies_[i];
    if (in.get<uint8_t>() != (r.body != nullptr))
      throw std::runtime_error("physics_ode: body '" + r.name +
                               "' is static in one of the state and the scene, not both");
    if (r.body == nullptr) {
      double pose[CUBSIM_POSE_SIZE];
      for (double& v : pose) v = in.get<double>();
      set_frame(static_cast<int32_t>(i), frame_of(pose));
      continue;
    }
    double p[3], v[3], w[3];
    dQuaternion q;
    for (double* target : {p, v, w})
      for (int k = 0; k < 3; ++k) target[k] = in.get<double>();
    for (int k = 0; k < 4; ++k) q[k] = in.get<double>();
    dBodySetPosition(r.body, p[0], p[1], p[2]);
    dBodySetQuaternion(r.body, q);
    dBodySetLinearVel(r.body, v[0], v[1], v[2]);
    dBodySetAngularVel(r.body, w[0], w[1], w[2]);
    // The state holds no rest counters (ODE keeps them private): a loaded body starts awake
    // and comes to rest again auto_disable_time later.
    dBodyEnable(r.body);
  }
}

}  // namespace cubsim::ode
