// The ports of each robot: /<robot>/state (every moving joint, every step), /<robot>/command
// (joint commands, by URDF joint name or in state order) and /<robot>/touch (the normal force
// on the body of each of the robot's touch sensors).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "joint_controllers.hpp"

namespace cubsim::ode {

class ModelPorts {
 public:
  ModelPorts(Plugin& plugin, const cubsim_scene& scene, const JointSet& joints);

  // Applies the commands that arrived since the last call.
  void read_commands(JointControllers& controllers);
  void publish(const JointSet& joints, const std::vector<double>& body_normal_force);

 private:
  struct Robot {
    std::string name;
    std::vector<size_t> joints;             // moving joints, in scene order
    std::map<std::string, size_t> by_name;  // URDF name -> scene joint index
    Output<JointState> state;
    Input<JointCommand> command;
    JointState message;
  };
  struct TouchSensors {
    std::vector<int32_t> bodies;
    Output<Vector> port;
    Vector message;
  };

  void apply(const Robot& robot, const JointCommand& command, JointControllers& controllers) const;
  size_t joint_named(const Robot& robot, const std::string& name) const;

  std::vector<Robot> robots_;
  std::vector<TouchSensors> touch_;
};

}  // namespace cubsim::ode
