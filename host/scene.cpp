// Flattens a WorldSpec into the ABI's cubsim_scene: world poses at all joints = 0.
#include "scene.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>

namespace cubsim::host {

namespace {

void write_pose(const Eigen::Isometry3d& pose, double out[CUBSIM_POSE_SIZE]) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d p = pose.translation();
  const double values[CUBSIM_POSE_SIZE] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
  std::copy(values, values + CUBSIM_POSE_SIZE, out);
}

void write_vector(const Eigen::Vector3d& v, double out[3]) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

// The child frame's motion about (or along) the joint axis at the joint's initial position.
Eigen::Isometry3d joint_motion(const RobotSpec& robot, const Joint& joint) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  const auto it = robot.initial_positions.find(joint.name);
  if (it == robot.initial_positions.end()) return motion;
  if (joint.type == CUBSIM_JOINT_PRISMATIC)
    motion.translate(it->second * joint.axis);
  else if (joint.type != CUBSIM_JOINT_FIXED)
    motion.rotate(Eigen::AngleAxisd(it->second, joint.axis.normalized()));
  return motion;
}

// Link frames in the world with every joint at its initial position (0 unless the world says):
// robot pose times the chain of joint origins and joint motions.
std::map<std::string, Eigen::Isometry3d> link_world_poses(const RobotSpec& robot) {
  std::map<std::string, Eigen::Isometry3d> poses;
  poses[robot.model.root_link] = robot.pose.isometry();
  // The loader guarantees a tree; each pass places the children of links already placed.
  for (bool progress = true; progress;) {
    progress = false;
    for (const Joint& joint : robot.model.joints) {
      auto parent = poses.find(joint.parent);
      if (parent == poses.end() || poses.count(joint.child)) continue;
      poses[joint.child] = parent->second * joint.origin.isometry() * joint_motion(robot, joint);
      progress = true;
    }
  }
  for (const Link& link : robot.model.links) {
    if (!poses.count(link.name)) {
      throw LoadError(link.where, "link '" + link.name + "' is not connected to root link '" +
                                      robot.model.root_link + "'");
    }
  }
  return poses;
}

std::array<double, 6> rotated_inertia(const Inertial& inertial) {
  const auto& i = inertial.inertia;
  Eigen::Matrix3d tensor;
  tensor << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
  const Eigen::Matrix3d r = inertial.origin.rotation.toRotationMatrix();
  const Eigen::Matrix3d in_link = r * tensor * r.transpose();
  return {in_link(0, 0), in_link(0, 1), in_link(0, 2), in_link(1, 1), in_link(1, 2), in_link(2, 2)};
}

// Solid bodies of uniform density about their centre, in their own axes (cylinder along z).
std::array<double, 6> solid_inertia(const Geometry& g, double mass) {
  const auto& d = g.dims;
  switch (g.shape) {
    case CUBSIM_SHAPE_BOX:
      return {mass * (d[1] * d[1] + d[2] * d[2]) / 12, 0, 0,
              mass * (d[0] * d[0] + d[2] * d[2]) / 12, 0, mass * (d[0] * d[0] + d[1] * d[1]) / 12};
    case CUBSIM_SHAPE_SPHERE: {
      const double moment = 0.4 * mass * d[0] * d[0];
      return {moment, 0, 0, moment, 0, moment};
    }
    default: {
      const double side = mass * (3 * d[0] * d[0] + d[1] * d[1]) / 12;
      return {side, 0, 0, side, 0, mass * d[0] * d[0] / 2};
    }
  }
}

double solid_volume(const Geometry& g) {
  const auto& d = g.dims;
  switch (g.shape) {
    case CUBSIM_SHAPE_BOX:
      return d[0] * d[1] * d[2];
    case CUBSIM_SHAPE_SPHERE:
      return 4.0 / 3.0 * std::numbers::pi * d[0] * d[0] * d[0];
    default:
      return std::numbers::pi * d[0] * d[0] * d[1];
  }
}

struct MassProperties {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // in the object's frame
  std::array<double, 6> inertia{};                // about the com, object-frame axes
};

// Uniform density over all solids (overlaps counted twice, as a modeller would expect of
// stacked primitives): mass shares by volume, the parallel-axis theorem about the common centre.
MassProperties compound_mass(const std::vector<ObjectGeom>& solids, double mass) {
  MassProperties result;
  double volume = 0;
  for (const ObjectGeom& s : solids) volume += solid_volume(s.geometry);
  if (mass <= 0 || volume <= 0) return result;
  for (const ObjectGeom& s : solids)
    result.com += mass * solid_volume(s.geometry) / volume * s.origin.position;
  result.com /= mass;
  Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
  for (const ObjectGeom& s : solids) {
    const double m = mass * solid_volume(s.geometry) / volume;
    const std::array<double, 6> i = solid_inertia(s.geometry, m);
    Eigen::Matrix3d own;
    own << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
    const Eigen::Matrix3d r = s.origin.rotation.toRotationMatrix();
    const Eigen::Vector3d d = s.origin.position - result.com;
    total += r * own * r.transpose() +
             m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  result.inertia = {total(0, 0), total(0, 1), total(0, 2), total(1, 1), total(1, 2), total(2, 2)};
  return result;
}

cubsim_geom make_geom(const Geometry& geometry, const Transform& origin, bool collides,
                      bool visible) {
  cubsim_geom geom{};
  geom.size = sizeof(cubsim_geom);
  geom.shape = geometry.shape;
  std::copy(geometry.dims.begin(), geometry.dims.end(), geom.dims);
  write_pose(origin.isometry(), geom.pose);
  geom.rgba[0] = geom.rgba[1] = geom.rgba[2] = 0.7f;
  geom.rgba[3] = 1.0f;
  geom.collides = collides ? 1 : 0;
  geom.visible = visible ? 1 : 0;
  geom.mu = -1;
  geom.bounce = -1;
  return geom;
}

}  // namespace

class SceneBuilder {
 public:
  explicit SceneBuilder(Scene& scene) : scene_(scene) {}

  void add_robot(const RobotSpec& robot) {
    const std::map<std::string, Eigen::Isometry3d> poses = link_world_poses(robot);
    for (const Link& link : robot.model.links) add_link(robot, link, poses.at(link.name));
    for (const Joint& joint : robot.model.joints) add_joint(robot, joint, poses.at(joint.child));
    if (robot.fixed_base) add_world_fixed(robot, poses.at(robot.model.root_link));
    for (const Part& part : robot.model.parts) add_part(robot, part);
    for (const Sensor& sensor : robot.model.sensors) add_sensor(robot, sensor);
  }

  void add_object(const ObjectSpec& object) {
    cubsim_body body = new_body(object.name, object.name, object.name, object.pose.isometry());
    body.is_static = object.is_static ? 1 : 0;
    body.mass = object.is_static ? 0 : object.mass;
    const MassProperties mass = compound_mass(object.geoms, body.mass);
    write_vector(mass.com, body.com);
    std::copy(mass.inertia.begin(), mass.inertia.end(), body.inertia);
    std::vector<cubsim_geom> geoms;
    for (const ObjectGeom& solid : object.geoms) {
      cubsim_geom geom = make_geom(solid.geometry, solid.origin, true, true);
      std::copy(solid.rgba.begin(), solid.rgba.end(), geom.rgba);
      geom.mu = object.mu;
      geom.bounce = object.bounce;
      geoms.push_back(geom);
    }
    scene_.geoms_.push_back(std::move(geoms));
    scene_.bodies_.push_back(body);
  }

  void add_light(const LightSpec& spec) {
    cubsim_light light{};
    light.size = sizeof(cubsim_light);
    std::copy(spec.position.begin(), spec.position.end(), light.position);
    std::copy(spec.rgb.begin(), spec.rgb.end(), light.rgb);
    light.directional = spec.directional ? 1 : 0;
    scene_.lights_.push_back(light);
  }

 private:
  cubsim_body new_body(const std::string& name, const std::string& model, const std::string& link,
                       const Eigen::Isometry3d& pose) {
    cubsim_body body{};
    body.size = sizeof(cubsim_body);
    body.name = scene_.keep(name);
    body.model = scene_.keep(model);
    body.link = scene_.keep(link);
    write_pose(pose, body.pose);
    return body;
  }

  void add_link(const RobotSpec& robot, const Link& link, const Eigen::Isometry3d& pose) {
    cubsim_body body = new_body(robot.name + "/" + link.name, robot.name, link.name, pose);
    // No <inertial>: mass 0; the physics backend decides how to simulate a massless link.
    if (link.inertial) {
      body.mass = link.inertial->mass;
      write_vector(link.inertial->origin.position, body.com);
      const std::array<double, 6> inertia = rotated_inertia(*link.inertial);
      std::copy(inertia.begin(), inertia.end(), body.inertia);
    }
    std::vector<cubsim_geom> geoms;
    // Many URDFs give only visuals and expect them to collide.
    const bool visuals_collide = link.collisions.empty();
    for (const Visual& visual : link.visuals) {
      cubsim_geom geom = make_geom(visual.geometry, visual.origin, visuals_collide, true);
      std::copy(visual.rgba.begin(), visual.rgba.end(), geom.rgba);
      geom.mesh_uri = mesh_uri(visual.geometry);
      geoms.push_back(geom);
    }
    for (const Collision& collision : link.collisions) {
      cubsim_geom geom = make_geom(collision.geometry, collision.origin, true, false);
      geom.mesh_uri = mesh_uri(collision.geometry);
      geoms.push_back(geom);
    }
    scene_.geoms_.push_back(std::move(geoms));
    scene_.bodies_.push_back(body);
  }

  const char* mesh_uri(const Geometry& geometry) {
    return geometry.shape == CUBSIM_SHAPE_MESH ? scene_.keep(geometry.mesh_uri) : nullptr;
  }

  cubsim_joint new_joint(const std::string& model, const std::string& name, int type) {
    cubsim_joint joint{};
    joint.size = sizeof(cubsim_joint);
    joint.name = scene_.keep(model + "/" + name);
    joint.model = scene_.keep(model);
    joint.joint = scene_.keep(name);
    joint.type = type;
    return joint;
  }

  void add_joint(const RobotSpec& robot, const Joint& spec, const Eigen::Isometry3d& child_pose) {
    cubsim_joint joint = new_joint(robot.name, spec.name, spec.type);
    joint.parent = scene_.find_body(robot.name + "/" + spec.parent);
    joint.child = scene_.find_body(robot.name + "/" + spec.child);
    write_vector(child_pose.translation(), joint.anchor);
    write_vector((child_pose.linear() * spec.axis).normalized(), joint.axis);
    joint.has_limits = spec.has_limits ? 1 : 0;
    joint.lower = spec.lower;
    joint.upper = spec.upper;
    joint.effort = spec.effort;
    joint.velocity = spec.velocity;
    joint.damping = spec.damping;
    joint.friction = spec.friction;
    const auto initial = robot.initial_positions.find(spec.name);
    joint.initial_position = initial == robot.initial_positions.end() ? 0.0 : initial->second;
    scene_.joints_.push_back(joint);
  }

  void add_world_fixed(const RobotSpec& robot, const Eigen::Isometry3d& root_pose) {
    cubsim_joint joint = new_joint(robot.name, "world_fixed", CUBSIM_JOINT_FIXED);
    joint.parent = -1;
    joint.child = scene_.find_body(robot.name + "/" + robot.model.root_link);
    write_vector(root_pose.translation(), joint.anchor);
    write_vector(Eigen::Vector3d::UnitZ(), joint.axis);
    scene_.joints_.push_back(joint);
  }

  void add_part(const RobotSpec& robot, const Part& spec) {
    std::vector<cubsim_motor>& motors = scene_.part_motors_.emplace_back();
    for (const Motor& motor_spec : spec.motors) {
      std::vector<int32_t>& joints = scene_.motor_joints_.emplace_back();
      std::vector<double>& gains = scene_.motor_gains_.emplace_back();
      for (const Drive& drive : motor_spec.drives) {
        joints.push_back(scene_.find_joint(robot.name + "/" + drive.joint));
        gains.push_back(drive.gain);
      }
      cubsim_motor motor{};
      motor.size = sizeof(cubsim_motor);
      motor.name = scene_.keep(motor_spec.name);
      motor.drive_count = static_cast<uint32_t>(joints.size());
      motor.joints = joints.data();
      motor.gains = gains.data();
      motor.lower = motor_spec.lower;
      motor.upper = motor_spec.upper;
      motors.push_back(motor);
    }
    cubsim_part part{};
    part.size = sizeof(cubsim_part);
    part.model = scene_.keep(robot.name);
    part.name = scene_.keep(spec.name);
    part.motor_count = static_cast<uint32_t>(motors.size());
    part.motors = motors.data();
    scene_.parts_.push_back(part);
  }

  void add_sensor(const RobotSpec& robot, const Sensor& spec) {
    cubsim_sensor sensor{};
    sensor.size = sizeof(cubsim_sensor);
    sensor.model = scene_.keep(robot.name);
    sensor.name = scene_.keep(spec.name);
    sensor.type = scene_.keep(spec.type);
    sensor.body = scene_.find_body(robot.name + "/" + spec.link);
    write_pose(spec.origin.isometry(), sensor.pose);
    scene_.sensors_.push_back(sensor);
  }

  Scene& scene_;
};

Scene::Scene(const WorldSpec& world) {
  SceneBuilder builder(*this);
  for (const RobotSpec& robot : world.robots) builder.add_robot(robot);
  for (const ObjectSpec& object : world.objects) builder.add_object(object);
  for (const LightSpec& light : world.lights) builder.add_light(light);
  if (world.lights.empty()) builder.add_light(LightSpec{});
  // The geom vectors are complete only now, so their addresses are final.
  for (size_t i = 0; i < bodies_.size(); ++i) {
    bodies_[i].geom_count = static_cast<uint32_t>(geoms_[i].size());
    bodies_[i].geoms = geoms_[i].empty() ? nullptr : geoms_[i].data();
  }
  scene_.size = sizeof(cubsim_scene);
  std::copy(world.gravity.begin(), world.gravity.end(), scene_.gravity);
  scene_.step = world.step;
  scene_.ground_plane = world.ground_plane ? 1 : 0;
  scene_.body_count = static_cast<uint32_t>(bodies_.size());
  scene_.bodies = bodies_.data();
  scene_.joint_count = static_cast<uint32_t>(joints_.size());
  scene_.joints = joints_.data();
  scene_.part_count = static_cast<uint32_t>(parts_.size());
  scene_.parts = parts_.data();
  scene_.sensor_count = static_cast<uint32_t>(sensors_.size());
  scene_.sensors = sensors_.data();
  scene_.light_count = static_cast<uint32_t>(lights_.size());
  scene_.lights = lights_.data();
}

int32_t Scene::find_body(const std::string& name) const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    if (name == bodies_[i].name) return static_cast<int32_t>(i);
  }
  return -1;
}

int32_t Scene::find_joint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (name == joints_[i].name) return static_cast<int32_t>(i);
  }
  return -1;
}

const char* Scene::keep(const std::string& text) {
  return strings_.emplace_back(text).c_str();
}

}  // namespace cubsim::host
