#include "model_ports.hpp"

#include <stdexcept>

namespace cubsim::ode {
namespace {

std::string text(const char* s) {
  return s ? s : "";
}

template <typename T>
T& entry_for(std::vector<T>& items, std::map<std::string, size_t>& index, const std::string& key) {
  const auto [it, added] = index.emplace(key, items.size());
  if (added) items.emplace_back();
  return items[it->second];
}

}  // namespace

ModelPorts::ModelPorts(Plugin& plugin, const cubsim_scene& scene, const JointSet& joints) {
  std::map<std::string, size_t> robot_index;
  for (size_t i = 0; i < joints.size(); ++i) {
    if (!joints.is_moving(i)) continue;
    Robot& robot = entry_for(robots_, robot_index, joints[i].model);
    robot.name = joints[i].model;
    robot.joints.push_back(i);
    robot.by_name.emplace(joints[i].urdf_name, i);
    robot.message.names.push_back(joints[i].urdf_name);
  }
  for (Robot& robot : robots_) {
    robot.state = plugin.output<JointState>("/" + robot.name + "/state");
    robot.command = plugin.input<JointCommand>("/" + robot.name + "/command");
  }
  std::map<std::string, size_t> touch_index;
  std::vector<std::string> touch_models;
  for (uint32_t i = 0; i < scene.sensor_count; ++i) {
    const cubsim_sensor& sensor = scene.sensors[i];
    if (text(sensor.type) != "touch") continue;
    if (sensor.body < 0 || static_cast<uint32_t>(sensor.body) >= scene.body_count)
      throw std::invalid_argument("physics_ode: touch sensor '" + text(sensor.name) +
                                  "' is attached to body " + std::to_string(sensor.body) +
                                  ", which the scene does not have");
    if (touch_index.count(text(sensor.model)) == 0) touch_models.push_back(text(sensor.model));
    TouchSensors& group = entry_for(touch_, touch_index, text(sensor.model));
    group.bodies.push_back(sensor.body);
    group.message.names.push_back(text(sensor.name));
  }
  for (size_t k = 0; k < touch_.size(); ++k) {
    touch_[k].port = plugin.output<Vector>("/" + touch_models[k] + "/touch");
    touch_[k].message.values.assign(touch_[k].bodies.size(), 0.0);
  }
}

size_t ModelPorts::joint_named(const Robot& robot, const std::string& name) const {
  const auto it = robot.by_name.find(name);
  if (it != robot.by_name.end()) return it->second;
  std::string known;
  for (const auto& [joint, index] : robot.by_name) known += (known.empty() ? "" : ", ") + joint;
  throw std::invalid_argument(
      "physics_ode: a command on /" + robot.name + "/command names joint '" + name +
      "', which is not a moving joint of '" + robot.name + "'; its moving joints are: " + known);
}

void ModelPorts::apply(const Robot& robot, const JointCommand& command,
                       JointControllers& controllers) const {
  const std::string port = "/" + robot.name + "/command";
  if (command.modes.size() != command.values.size())
    throw std::invalid_argument("physics_ode: a command on " + port +
                                " has no modes; give one mode per value");
  if (command.names.empty() && command.values.size() > robot.joints.size())
    throw std::invalid_argument("physics_ode: a command on " + port + " has " +
                                std::to_string(command.values.size()) +
                                " values without names, but '" + robot.name + "' has " +
                                std::to_string(robot.joints.size()) + " moving joints");
  for (size_t k = 0; k < command.values.size(); ++k) {
    const size_t joint =
        command.names.empty() ? robot.joints[k] : joint_named(robot, command.names[k]);
    const double ref_speed = command.ref_speed.empty() ? 0.0 : command.ref_speed[k];
    controllers.command(joint, command.modes[k], command.values[k], ref_speed);
  }
}

void ModelPorts::read_commands(JointControllers& controllers) {
  for (Robot& robot : robots_)
    if (const auto received = robot.command.take_new())
      apply(robot, received->payload, controllers);
}

void ModelPorts::publish(const JointSet& joints, const std::vector<double>& body_normal_force) {
  for (Robot& robot : robots_) {
    JointState& m = robot.message;
    m.position.resize(robot.joints.size());
    m.velocity.resize(robot.joints.size());
    m.effort.resize(robot.joints.size());
    for (size_t k = 0; k < robot.joints.size(); ++k) {
      m.position[k] = joints.position(robot.joints[k]);
      m.velocity[k] = joints.velocity(robot.joints[k]);
      m.effort[k] = joints.effort(robot.joints[k]);
    }
    robot.state.publish(m);
  }
  for (TouchSensors& group : touch_) {
    for (size_t k = 0; k < group.bodies.size(); ++k)
      group.message.values[k] = body_normal_force[static_cast<size_t>(group.bodies[k])];
    group.port.publish(group.message);
  }
}

}  // namespace cubsim::ode
