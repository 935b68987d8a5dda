#include "commands.hpp"
#include "describe.hpp"

#include <iostream>

namespace cubsim::host {

int describe_robot_command(const std::filesystem::path& urdf, bool json) {
  try {
    return describe_robot(urdf, json, std::cout);
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
}

}  // namespace cubsim::host
