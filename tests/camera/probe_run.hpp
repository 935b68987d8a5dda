// Runs camera_probe's world in the real cubsim executable (with no DISPLAY) and returns what it
// reported, plus the pinhole projection of a world point into a reported eye image.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace camera_test {

struct RunResult {
  int exit_code = -1;
  std::string output;
  nlohmann::json probe;   // metrics.probe of the report, or null
  nlohmann::json camera;  // metrics.camera, or null
};

inline RunResult run_world(const std::string& world, const std::string& name,
                           const std::string& extra = "") {
  const auto dir = std::filesystem::path(SCRATCH_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto report = dir / "report.json";
  const std::string command = std::string(CUBSIM_EXE) + " run " + CAMERA_TEST_WORLDS_DIR + "/" +
                              world + " --duration 2 --report " + report.string() + " --output " +
                              dir.string() + " " + extra + " 2>&1";
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  size_t n = 0;
  while (pipe && (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pipe ? pclose(pipe) : -1;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(report);
  if (in) {
    const auto json = nlohmann::json::parse(in, nullptr, false);
    if (json.contains("metrics") && json["metrics"].contains("probe"))
      result.probe = json["metrics"]["probe"];
    if (json.contains("metrics") && json["metrics"].contains("camera"))
      result.camera = json["metrics"]["camera"];
  }
  return result;
}

inline Eigen::Isometry3d camera_pose(const nlohmann::json& eye) {
  const auto& p = eye["pose"];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const auto at = [&](int i) { return p[static_cast<size_t>(i)].get<double>(); };
  t.translation() = Eigen::Vector3d(at(0), at(1), at(2));
  t.linear() = Eigen::Quaterniond(at(3), at(4), at(5), at(6)).normalized().toRotationMatrix();
  return t;
}

inline Eigen::Vector3d in_camera(const nlohmann::json& eye, const Eigen::Vector3d& world) {
  return camera_pose(eye).inverse() * world;
}

// (u, v) of a world point in the eye's image, OpenCV conventions.
inline Eigen::Vector2d project(const nlohmann::json& eye, const Eigen::Vector3d& world) {
  const Eigen::Vector3d c = in_camera(eye, world);
  return {eye["fx"].get<double>() * c.x() / c.z() + eye["cx"].get<double>(),
          eye["fy"].get<double>() * c.y() / c.z() + eye["cy"].get<double>()};
}

inline Eigen::Vector3d target(const nlohmann::json& probe) {
  return Eigen::Vector3d(probe["target"][0].get<double>(), probe["target"][1].get<double>(),
                         probe["target"][2].get<double>());
}

}  // namespace camera_test
