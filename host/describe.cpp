#include "describe.hpp"

#include <cubsim/cubsim.h>

#include <cmath>
#include <iomanip>

namespace cubsim::host {

namespace {

const char* joint_type_name(int type) {
  switch (type) {
    case CUBSIM_JOINT_REVOLUTE:
      return "revolute";
    case CUBSIM_JOINT_CONTINUOUS:
      return "continuous";
    case CUBSIM_JOINT_PRISMATIC:
      return "prismatic";
    case CUBSIM_JOINT_FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

// JSON has no infinity: an unlimited bound is null.
nlohmann::json bound(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json joint_json(const Joint& joint) {
  nlohmann::json entry = {{"name", joint.name},     {"type", joint_type_name(joint.type)},
                          {"parent", joint.parent}, {"child", joint.child},
                          {"lower", nullptr},       {"upper", nullptr}};
  if (joint.has_limits) {
    entry["lower"] = joint.lower;
    entry["upper"] = joint.upper;
  }
  return entry;
}

void print_text(const RobotModel& robot, std::ostream& out) {
  const std::ios_base::fmtflags caller_format = out.flags();
  const std::streamsize caller_precision = out.precision();
  out << "robot " << robot.name << " (" << robot.file.string() << ")\n"
      << "  links: " << robot.links.size() << ", joints: " << robot.joints.size()
      << ", controllable joints: " << robot.controllable_joint_count()
      << ", total mass: " << std::fixed << std::setprecision(3) << robot.total_mass() << " kg\n"
      << "  root link: " << robot.root_link << "\n  joints:\n";
  for (const Joint& joint : robot.joints) {
    out << "    " << std::left << std::setw(24) << joint.name << std::setw(11)
        << joint_type_name(joint.type) << joint.parent << " -> " << joint.child;
    if (joint.has_limits) out << "  [" << joint.lower << ", " << joint.upper << "]";
    out << "\n";
  }
  if (robot.parts.empty()) out << "  parts: none (no part map beside the URDF)\n";
  for (const Part& part : robot.parts) {
    out << "  part " << part.name << ":";
    for (const Motor& motor : part.motors) out << " " << motor.name;
    out << "\n";
  }
  for (const Sensor& sensor : robot.sensors) {
    out << "  sensor " << sensor.name << " (" << sensor.type << ") on " << sensor.link << "\n";
  }
  for (const std::string& warning : robot.warnings) out << "  warning: " << warning << "\n";
  out.flags(caller_format);
  out.precision(caller_precision);
}

}  // namespace

nlohmann::json describe_json(const RobotModel& robot) {
  nlohmann::json parts = nlohmann::json::object();
  nlohmann::json motors = nlohmann::json::array();
  for (const Part& part : robot.parts) {
    nlohmann::json names = nlohmann::json::array();
    for (const Motor& motor : part.motors) {
      names.push_back(motor.name);
      nlohmann::json drives = nlohmann::json::array();
      for (const Drive& drive : motor.drives) {
        drives.push_back({{"joint", drive.joint}, {"gain", drive.gain}});
      }
      motors.push_back({{"name", motor.name},
                        {"part", part.name},
                        {"lower", bound(motor.lower)},
                        {"upper", bound(motor.upper)},
                        {"drives", drives}});
    }
    parts[part.name] = names;
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const Joint& joint : robot.joints) joints.push_back(joint_json(joint));
  nlohmann::json sensors = nlohmann::json::array();
  for (const Sensor& sensor : robot.sensors) {
    sensors.push_back({{"name", sensor.name}, {"type", sensor.type}, {"link", sensor.link}});
  }
  return {{"robot", robot.name},
          {"file", robot.file.string()},
          {"links", robot.links.size()},
          {"joints", robot.joints.size()},
          {"controllable_joints", robot.controllable_joint_count()},
          {"total_mass_kg", robot.total_mass()},
          {"root_link", robot.root_link},
          {"parts", parts},
          {"motors", motors},
          {"joint_list", joints},
          {"sensors", sensors},
          {"part_map", robot.part_map_file.string()},
          {"warnings", robot.warnings}};
}

int describe_robot(const std::filesystem::path& urdf, bool json, std::ostream& out) {
  const RobotModel robot = load_urdf(urdf);
  if (json) {
    out << describe_json(robot).dump(2) << "\n";
  } else {
    print_text(robot, out);
  }
  return 0;
}

}  // namespace cubsim::host
