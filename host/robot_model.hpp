// A robot as its URDF (and optional part map) describe it: links, joints, parts, sensors.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "load_error.hpp"

namespace cubsim::host {

struct Transform {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d isometry() const;
};

// URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z,
// i.e. R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Quaterniond rotation_from_rpy(const Eigen::Vector3d& rpy);

struct Geometry {
  int shape = 0;                 // CUBSIM_SHAPE_*
  std::array<double, 3> dims{};  // box: x y z; sphere: r; cylinder: r, length; mesh: scale
  std::string mesh_uri;          // resolved path (package:// and relative paths resolved)
};

struct Visual {
  Transform origin;
  Geometry geometry;
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

struct Collision {
  Transform origin;
  Geometry geometry;
};

struct Inertial {
  Transform origin;  // of the centre of mass and the inertia axes, in the link frame
  double mass = 0;
  std::array<double, 6> inertia{};  // ixx ixy ixz iyy iyz izz
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<Visual> visuals;
  std::vector<Collision> collisions;
  SourceLocation where;
};

struct Joint {
  std::string name;
  int type = 0;  // CUBSIM_JOINT_*
  std::string parent, child;
  Transform origin;  // child frame in the parent frame at position 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  bool has_limits = false;
  double lower = 0, upper = 0, effort = 0, velocity = 0;
  double damping = 0, friction = 0;
  SourceLocation where;
};

// One URDF joint driven by a motor: joint position = gain * motor position.
struct Drive {
  std::string joint;
  double gain = 1;
};

struct Motor {
  std::string name;
  std::vector<Drive> drives;
  double lower = 0, upper = 0;  // rad (or m); from the single driven joint's URDF limits by default
  SourceLocation where;
};

struct Part {
  std::string name;
  std::vector<Motor> motors;  // in the part's order
  SourceLocation where;
};

struct Sensor {
  std::string name, type, link;
  Transform origin;  // in the link frame
};

struct RobotModel {
  std::string name;
  std::filesystem::path file;
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::string root_link;
  std::vector<Part> parts;  // empty without a part map
  std::vector<Sensor> sensors;
  std::filesystem::path part_map_file;  // empty when none
  std::vector<std::string> warnings;    // non-fatal problems ("file:line: ..."), e.g. lost meshes

  double total_mass() const;
  // With a part map: the number of motors; without: every joint that is not fixed.
  int controllable_joint_count() const;
  const Link* find_link(const std::string& name) const;
  const Joint* find_joint(const std::string& name) const;
};

// Parses a URDF file, and its part map `<stem>.parts.xml` beside it when it exists.
// Throws LoadError ("file:line: ...") on anything it cannot accept.
RobotModel load_urdf(const std::filesystem::path& file);

}  // namespace cubsim::host
