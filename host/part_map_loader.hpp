// A robot's part map (`<urdf stem>.parts.xml`): which motors form each part, and its sensors.
#pragma once

#include <filesystem>

#include "robot_model.hpp"

namespace cubsim::host {

// Reads the part map into robot.parts, robot.sensors and robot.part_map_file; every joint and
// link it names must exist in `robot`. Throws LoadError ("file:line: ...").
void load_part_map(const std::filesystem::path& file, RobotModel& robot);

}  // namespace cubsim::host
