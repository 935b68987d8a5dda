// The backend-neutral scene: the world and its robots flattened into bodies, geoms and joints
// in world coordinates, owned here and exposed as the ABI's cubsim_scene.
#pragma once

#include <cubsim/cubsim.h>

#include <deque>
#include <string>
#include <vector>

#include "world_spec.hpp"

namespace cubsim::host {

class Scene {
 public:
  explicit Scene(const WorldSpec& world);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const cubsim_scene& c() const { return scene_; }
  int32_t find_body(const std::string& name) const;   // -1 when absent
  int32_t find_joint(const std::string& name) const;  // -1 when absent

 private:
  friend class SceneBuilder;
  const char* keep(const std::string& text);  // a stable copy for the C structs

  std::deque<std::string> strings_;
  std::vector<std::vector<cubsim_geom>> geoms_;
  std::vector<cubsim_body> bodies_;
  std::vector<cubsim_joint> joints_;
  std::deque<std::vector<int32_t>> motor_joints_;
  std::deque<std::vector<double>> motor_gains_;
  std::deque<std::vector<cubsim_motor>> part_motors_;
  std::vector<cubsim_part> parts_;
  std::vector<cubsim_sensor> sensors_;
  std::vector<cubsim_light> lights_;
  cubsim_scene scene_{};
};

}  // namespace cubsim::host
