#include "scene_builder.hpp"

#include <cmath>

namespace cubsim::test {

Pose at(double x, double y, double z) {
  return {x, y, z, 1, 0, 0, 0};
}

Pose at(double x, double y, double z, double angle, double ax, double ay, double az) {
  const double s = std::sin(angle / 2);
  return {x, y, z, std::cos(angle / 2), ax * s, ay * s, az * s};
}

Shape box(double x, double y, double z) {
  return {CUBSIM_SHAPE_BOX, {x, y, z}};
}
Shape sphere(double radius) {
  return {CUBSIM_SHAPE_SPHERE, {radius, 0, 0}};
}
Shape cylinder(double radius, double length) {
  return {CUBSIM_SHAPE_CYLINDER, {radius, length, 0}};
}

namespace {

std::array<double, 6> solid_inertia(const Shape& s, double m) {
  const auto& d = s.dims;
  if (s.shape == CUBSIM_SHAPE_SPHERE) {
    const double i = 0.4 * m * d[0] * d[0];
    return {i, 0, 0, i, 0, i};
  }
  if (s.shape == CUBSIM_SHAPE_CYLINDER) {
    const double side = m * (3 * d[0] * d[0] + d[1] * d[1]) / 12;
    return {side, 0, 0, side, 0, 0.5 * m * d[0] * d[0]};
  }
  return {m * (d[1] * d[1] + d[2] * d[2]) / 12, 0, 0,
          m * (d[0] * d[0] + d[2] * d[2]) / 12, 0, m * (d[0] * d[0] + d[1] * d[1]) / 12};
}

}  // namespace

LinkSpec link_at(const std::string& model, const std::string& link, const Pose& pose, double mass) {
  LinkSpec spec;
  spec.model = model;
  spec.link = link;
  spec.pose = pose;
  spec.mass = mass;
  return spec;
}

JointSpec hinge(const std::string& model, const std::string& name, int32_t parent, int32_t child,
                std::array<double, 3> anchor, std::array<double, 3> axis, double effort) {
  JointSpec spec;
  spec.model = model;
  spec.name = name;
  spec.parent = parent;
  spec.child = child;
  spec.anchor = anchor;
  spec.axis = axis;
  spec.effort = effort;
  return spec;
}

JointSpec fixed_joint(const std::string& model, const std::string& name, int32_t parent,
                      int32_t child, std::array<double, 3> anchor) {
  JointSpec spec = hinge(model, name, parent, child, anchor, {1, 0, 0}, 0);
  spec.type = CUBSIM_JOINT_FIXED;
  return spec;
}

SceneBuilder& SceneBuilder::gravity(double x, double y, double z) {
  scene_.gravity[0] = x, scene_.gravity[1] = y, scene_.gravity[2] = z;
  return *this;
}

SceneBuilder& SceneBuilder::ground(bool on) {
  scene_.ground_plane = on ? 1 : 0;
  return *this;
}

const char* SceneBuilder::keep(const std::string& text) {
  return strings_.emplace_back(text).c_str();
}

int32_t SceneBuilder::add_body(const std::string& name, const std::string& model,
                               const std::string& link, const Pose& pose, double mass,
                               const std::array<double, 3>& com,
                               const std::array<double, 6>& inertia, bool is_static,
                               const std::vector<Shape>& shapes) {
  std::vector<cubsim_geom>& geoms = geoms_.emplace_back();
  for (const Shape& s : shapes) {
    cubsim_geom g{};
    g.size = sizeof(g);
    g.shape = s.shape;
    for (int i = 0; i < 3; ++i) g.dims[i] = s.dims[i];
    for (int i = 0; i < CUBSIM_POSE_SIZE; ++i) g.pose[i] = s.pose[i];
    g.rgba[0] = g.rgba[1] = g.rgba[2] = g.rgba[3] = 1;
    g.collides = 1;
    g.visible = 1;
    g.mu = s.mu;
    g.bounce = s.bounce;
    geoms.push_back(g);
  }
  cubsim_body b{};
  b.size = sizeof(b);
  b.name = keep(name);
  b.model = keep(model);
  b.link = keep(link);
  for (int i = 0; i < CUBSIM_POSE_SIZE; ++i) b.pose[i] = pose[i];
  b.mass = is_static ? 0 : mass;
  for (int i = 0; i < 3; ++i) b.com[i] = com[i];
  for (int i = 0; i < 6; ++i) b.inertia[i] = inertia[i];
  b.is_static = is_static ? 1 : 0;
  b.geom_count = static_cast<uint32_t>(geoms.size());
  b.geoms = geoms.data();
  bodies_.push_back(b);
  return static_cast<int32_t>(bodies_.size() - 1);
}

int32_t SceneBuilder::object(const std::string& name, const Shape& shape, const Pose& pose,
                             double mass, bool is_static) {
  return add_body(name, name, name, pose, mass, {0, 0, 0}, solid_inertia(shape, mass), is_static,
                  {shape});
}

int32_t SceneBuilder::link(const LinkSpec& spec) {
  return add_body(spec.model + "/" + spec.link, spec.model, spec.link, spec.pose, spec.mass,
                  spec.com, spec.inertia, false, spec.shapes);
}

int32_t SceneBuilder::joint(const JointSpec& spec) {
  cubsim_joint j{};
  j.size = sizeof(j);
  j.name = keep(spec.model + "/" + spec.name);
  j.model = keep(spec.model);
  j.joint = keep(spec.name);
  j.type = spec.type;
  j.parent = spec.parent;
  j.child = spec.child;
  for (int i = 0; i < 3; ++i) j.anchor[i] = spec.anchor[i], j.axis[i] = spec.axis[i];
  j.has_limits = spec.has_limits ? 1 : 0;
  j.lower = spec.lower;
  j.upper = spec.upper;
  j.effort = spec.effort;
  j.velocity = spec.velocity;
  j.initial_position = spec.initial_position;
  joints_.push_back(j);
  return static_cast<int32_t>(joints_.size() - 1);
}

void SceneBuilder::touch_sensor(const std::string& model, const std::string& name, int32_t body) {
  cubsim_sensor s{};
  s.size = sizeof(s);
  s.model = keep(model);
  s.name = keep(name);
  s.type = keep("touch");
  s.body = body;
  const Pose identity = at(0, 0, 0);
  for (int i = 0; i < CUBSIM_POSE_SIZE; ++i) s.pose[i] = identity[i];
  sensors_.push_back(s);
}

const cubsim_scene& SceneBuilder::scene() {
  scene_.body_count = static_cast<uint32_t>(bodies_.size());
  scene_.bodies = bodies_.data();
  scene_.joint_count = static_cast<uint32_t>(joints_.size());
  scene_.joints = joints_.data();
  scene_.sensor_count = static_cast<uint32_t>(sensors_.size());
  scene_.sensors = sensors_.data();
  return scene_;
}

}  // namespace cubsim::test
