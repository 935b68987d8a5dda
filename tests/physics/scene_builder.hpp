// Builds a cubsim_scene by hand for the physics tests, owning every string and array the C
// structs point to.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "harness.hpp"

namespace cubsim::test {

Pose at(double x, double y, double z);
// Position and a rotation of `angle` radians about the unit axis (ax, ay, az).
Pose at(double x, double y, double z, double angle, double ax, double ay, double az);

struct Shape {
  int32_t shape = CUBSIM_SHAPE_BOX;
  std::array<double, 3> dims{0.1, 0.1, 0.1};
  Pose pose = at(0, 0, 0);  // in the body frame
  double mu = -1, bounce = -1;
};
Shape box(double x, double y, double z);
Shape sphere(double radius);
Shape cylinder(double radius, double length);

struct LinkSpec {
  std::string model, link;
  Pose pose = at(0, 0, 0);
  double mass = 1;
  std::array<double, 3> com{0, 0, 0};
  std::array<double, 6> inertia{1e-3, 0, 0, 1e-3, 0, 1e-3};  // ixx ixy ixz iyy iyz izz
  std::vector<Shape> shapes;
};

struct JointSpec {
  std::string model, name;
  int32_t type = CUBSIM_JOINT_REVOLUTE;
  int32_t parent = -1, child = 0;
  std::array<double, 3> anchor{0, 0, 0}, axis{1, 0, 0};
  bool has_limits = false;
  double lower = 0, upper = 0;
  double effort = 0, velocity = 0;
  double initial_position = 0;
};

// The specs most robot tests start from; set the remaining fields on the result.
LinkSpec link_at(const std::string& model, const std::string& link, const Pose& pose, double mass);
JointSpec hinge(const std::string& model, const std::string& name, int32_t parent, int32_t child,
                std::array<double, 3> anchor, std::array<double, 3> axis, double effort);
JointSpec fixed_joint(const std::string& model, const std::string& name, int32_t parent,
                      int32_t child, std::array<double, 3> anchor);

class SceneBuilder {
 public:
  SceneBuilder& gravity(double x, double y, double z);
  SceneBuilder& ground(bool on);

  // An object with a solid, uniform inertia of its shape; mass 0 with is_static for tables.
  int32_t object(const std::string& name, const Shape& shape, const Pose& pose, double mass,
                 bool is_static = false);
  int32_t link(const LinkSpec& spec);
  int32_t joint(const JointSpec& spec);
  void touch_sensor(const std::string& model, const std::string& name, int32_t body);

  const cubsim_scene& scene();  // valid until the next change

 private:
  const char* keep(const std::string& text);
  int32_t add_body(const std::string& name, const std::string& model, const std::string& link,
                   const Pose& pose, double mass, const std::array<double, 3>& com,
                   const std::array<double, 6>& inertia, bool is_static,
                   const std::vector<Shape>& shapes);

  std::deque<std::string> strings_;
  std::deque<std::vector<cubsim_geom>> geoms_;
  std::vector<cubsim_body> bodies_;
  std::vector<cubsim_joint> joints_;
  std::vector<cubsim_sensor> sensors_;
  cubsim_scene scene_{sizeof(cubsim_scene),
                      {0, 0, -9.81},
                      0.001,
                      0,
                      0,
                      nullptr,
                      0,
                      nullptr,
                      0,
                      nullptr,
                      0,
                      nullptr,
                      0,
                      nullptr};
};

}  // namespace cubsim::test
