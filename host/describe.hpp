// `cubsim describe ROBOT.urdf`: what a robot file holds, as text or JSON.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "robot_model.hpp"

namespace cubsim::host {

// The robot as JSON: robot, links, joints, controllable_joints, total_mass_kg, parts
// (part -> motor names in order), joint_list, sensors, part_map, warnings.
nlohmann::json describe_json(const RobotModel& robot);

// Loads `urdf` (and its part map) and prints it; returns the exit code (0).
// Throws LoadError when the file is broken.
int describe_robot(const std::filesystem::path& urdf, bool json, std::ostream& out);

}  // namespace cubsim::host
