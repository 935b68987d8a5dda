#include "part_map_loader.hpp"

#include <cubsim/cubsim.h>

#include <limits>
#include <map>
#include <set>

#include "xml_reading.hpp"

namespace cubsim::host {

using tinyxml2::XMLElement;

namespace {

class PartMapReader {
 public:
  PartMapReader(const std::filesystem::path& file, RobotModel& robot)
      : xml_(file, "part map"), robot_(robot) {}

  void read() {
    const XMLElement& root = xml_.root_named("parts");
    xml_.allow_attributes(root, {"robot"});
    if (auto name = xml_.text(root, "robot"); name && *name != robot_.name) {
      xml_.fail(root, "this part map is for robot '" + *name + "' but the URDF's robot is '" +
                          robot_.name + "'; fix robot= or use the right file");
    }
    for (const XMLElement* e = root.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "part") {
        robot_.parts.push_back(read_part(*e));
      } else if (tag == "sensor") {
        robot_.sensors.push_back(read_sensor(*e));
      } else {
        xml_.fail_unknown_element(*e, "<part>, <sensor>");
      }
    }
    robot_.part_map_file = xml_.path();
  }

 private:
  Part read_part(const XMLElement& e) {
    xml_.allow_attributes(e, {"name"});
    Part part;
    part.where = xml_.where(e);
    part.name = xml_.required_text(e, "name", "name the part, e.g. head or left_arm");
    if (!part_names_.insert(part.name).second) {
      xml_.fail(e, "duplicate part '" + part.name + "'; part names must be unique");
    }
    for (const XMLElement* m = e.FirstChildElement(); m; m = m->NextSiblingElement()) {
      if (std::string_view(m->Name()) != "motor") xml_.fail_unknown_element(*m, "<motor>");
      part.motors.push_back(read_motor(*m));
    }
    return part;
  }

  Motor read_motor(const XMLElement& e) {
    xml_.allow_attributes(e, {"name", "joint", "lower", "upper"});
    Motor motor;
    motor.where = xml_.where(e);
    motor.name = xml_.required_text(e, "name", "name the motor");
    if (!motor_names_.insert(motor.name).second) {
      xml_.fail(e, "duplicate motor '" + motor.name + "'; motor names must be unique in a robot");
    }
    if (auto joint = xml_.text(e, "joint")) motor.drives.push_back({*joint, 1.0});
    for (const XMLElement* d = e.FirstChildElement(); d; d = d->NextSiblingElement()) {
      if (std::string_view(d->Name()) != "drive") xml_.fail_unknown_element(*d, "<drive>");
      xml_.allow_attributes(*d, {"joint", "gain"});
      motor.drives.push_back({xml_.required_text(*d, "joint", "name the URDF joint it drives"),
                              xml_.number_or(*d, "gain", 1.0)});
      if (motor.drives.back().gain == 0) xml_.fail(*d, "a drive's gain must not be 0");
    }
    if (motor.drives.empty()) {
      xml_.fail(e, "motor '" + motor.name +
                       "' drives no joint; add joint=\"...\" or <drive joint=\"...\"/> children");
    }
    // Several motors may drive one joint (eye version and vergence add up); one motor may not
    // name the same joint twice.
    std::set<std::string> driven_by_this_motor;
    for (const Drive& drive : motor.drives) check_drive(e, drive, driven_by_this_motor);
    read_motor_limits(e, motor);
    return motor;
  }

  void check_drive(const XMLElement& e, const Drive& drive, std::set<std::string>& driven) {
    const Joint* joint = robot_.find_joint(drive.joint);
    if (joint == nullptr) {
      xml_.fail(e, "unknown joint '" + drive.joint + "' (not in " + robot_.file.string() +
                       "); use a joint name from the URDF");
    }
    if (joint->type == CUBSIM_JOINT_FIXED) {
      xml_.fail(e, "joint '" + drive.joint + "' is fixed; a motor can only drive a moving joint");
    }
    if (!driven.insert(drive.joint).second) {
      xml_.fail(e, "joint '" + drive.joint + "' appears twice in one motor; list each joint once");
    }
  }

  void read_motor_limits(const XMLElement& e, Motor& motor) {
    std::optional<double> lower = xml_.number(e, "lower"), upper = xml_.number(e, "upper");
    if (lower.has_value() != upper.has_value()) {
      xml_.fail(e, "motor '" + motor.name + "' gives only one of lower= and upper=; give both");
    }
    if (lower) {
      if (*lower > *upper) xml_.fail(e, "motor '" + motor.name + "' has lower > upper");
      motor.lower = *lower;
      motor.upper = *upper;
      return;
    }
    if (motor.drives.size() > 1) {
      xml_.fail(e, "motor '" + motor.name +
                       "' drives several joints and needs its own lower= and upper= (rad)");
    }
    const Joint& joint = *robot_.find_joint(motor.drives.front().joint);
    const double gain = motor.drives.front().gain;
    if (!joint.has_limits) {
      motor.lower = -std::numeric_limits<double>::infinity();
      motor.upper = std::numeric_limits<double>::infinity();
      return;
    }
    motor.lower = std::min(joint.lower / gain, joint.upper / gain);
    motor.upper = std::max(joint.lower / gain, joint.upper / gain);
  }

  Sensor read_sensor(const XMLElement& e) {
    xml_.allow_attributes(e, {"name", "type", "link", "xyz", "rpy"});
    Sensor sensor;
    sensor.name = xml_.required_text(e, "name", "name the sensor");
    if (!sensor_names_.insert(sensor.name).second) {
      xml_.fail(e, "duplicate sensor '" + sensor.name + "'; sensor names must be unique");
    }
    sensor.type = xml_.required_text(e, "type", "e.g. touch, camera or imu");
    sensor.link = xml_.required_text(e, "link", "name the URDF link it is attached to");
    if (robot_.find_link(sensor.link) == nullptr) {
      xml_.fail(e, "unknown link '" + sensor.link + "' (not in " + robot_.file.string() +
                       "); use a link name from the URDF");
    }
    sensor.origin.position = xml_.vector3_or(e, "xyz", Eigen::Vector3d::Zero());
    sensor.origin.rotation = rotation_from_rpy(xml_.vector3_or(e, "rpy", Eigen::Vector3d::Zero()));
    return sensor;
  }

  XmlFile xml_;
  RobotModel& robot_;
  std::set<std::string> part_names_, motor_names_, sensor_names_;
};

}  // namespace

void load_part_map(const std::filesystem::path& file, RobotModel& robot) {
  PartMapReader(file, robot).read();
}

}  // namespace cubsim::host
