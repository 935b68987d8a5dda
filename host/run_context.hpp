// What every plugin instance of one run shares: the port bus, the scene, the clock, the metrics
// and the stop flag. Owned by the Simulation.
#pragma once

#include "port_bus.hpp"
#include "scene.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace cubsim::host {

class PluginInstance;

struct RunContext {
  PortBus bus;
  const Scene* scene = nullptr;
  PluginInstance* physics = nullptr;
  double sim_time = 0;
  uint64_t seed = 1;
  nlohmann::json metrics = nlohmann::json::object();
  std::filesystem::path output_dir;
  bool stop_requested = false;
  bool stop_failed = false;
  std::string stop_reason;
};

}  // namespace cubsim::host
