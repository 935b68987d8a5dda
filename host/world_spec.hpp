// A world file as the loader read it: physics, robots, objects, lights and the plugin list.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "load_error.hpp"
#include "robot_model.hpp"

namespace cubsim::host {

struct ParamValue {
  std::string value;
  SourceLocation where;
};

struct PluginSpec {
  std::string instance;           // unique in the world; the name --set and metrics use
  std::string plugin;             // the plugin's name, used to find its library
  std::filesystem::path library;  // library= resolved against the world's folder; empty: search
  double rate_hz = 0;             // 0: every physics step
  std::map<std::string, ParamValue> params;
  SourceLocation where;
};

struct RobotSpec {
  std::string name;
  std::filesystem::path urdf;  // resolved against the world file's folder
  Transform pose;
  bool fixed_base = true;
  std::map<std::string, double> initial_positions;  // URDF joint -> rad (or m); others start at 0
  RobotModel model;
  SourceLocation where;
};

// One solid of an object: its shape, where it sits in the object's frame, its colour.
struct ObjectGeom {
  Geometry geometry;
  Transform origin;
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

// A rigid object: one solid (shape= on <object>) or several (<geom> children: a basket, a
// teddy bear), moving as one body.
struct ObjectSpec {
  std::string name;
  std::vector<ObjectGeom> geoms;
  Transform pose;
  double mass = 0;
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};
  bool is_static = false;
  double mu = -1, bounce = -1;  // < 0: the world's default
  SourceLocation where;
};

struct LightSpec {
  std::array<double, 3> position{0, 0, 10};
  std::array<float, 3> rgb{1, 1, 1};
  bool directional = false;
  SourceLocation where;
};

struct WorldSpec {
  std::filesystem::path file;
  std::string name;
  uint64_t seed = 1;
  double duration = 0;  // seconds of sim time a run lasts; 0: not given (--duration or 10 s)
  std::array<double, 3> gravity{0, 0, -9.81};
  bool ground_plane = true;
  double step = 0.001;  // physics step, seconds
  PluginSpec physics;   // its settings (substeps, solver, erp, ...) are its params
  std::vector<RobotSpec> robots;
  std::vector<ObjectSpec> objects;
  std::vector<LightSpec> lights;
  std::vector<PluginSpec> plugins;  // in world-file order
};

// Parses a world file and every robot it names. Throws LoadError ("file:line: ...").
WorldSpec load_world(const std::filesystem::path& file);

// A --set override "instance.param=value": sets or adds the plugin parameter; "physics.step"
// (the physics instance's step) also sets WorldSpec::step. Throws LoadError for an unknown
// instance or text that is not of that form.
void apply_override(WorldSpec& world, const std::string& assignment);

}  // namespace cubsim::host
