// The baseline: a bare OSMesa program drawing the same scene as camera_osmesa (same meshes,
// same camera frames, same resolution) with nothing around it — client vertex arrays in world
// coordinates, no display lists, no ports, no host.
#pragma once

#include <GL/osmesa.h>
#include <cubsim/cubsim.h>

#include <array>
#include <cstdint>
#include <vector>

namespace camera_bench {

class BareOsmesa {
 public:
  explicit BareOsmesa(const cubsim_scene& scene);
  ~BareOsmesa();
  BareOsmesa(const BareOsmesa&) = delete;
  BareOsmesa& operator=(const BareOsmesa&) = delete;

  // Renders both eyes at the scene's initial poses and copies out RGB pixels.
  void render_stereo();
  const std::vector<uint8_t>& rgb() const { return rgb_; }

 private:
  struct Part {
    std::vector<float> positions, normals;
    std::array<float, 3> colour{};
  };
  void add_floor();
  void render_eye(const std::array<double, 16>& view);

  OSMesaContext context_ = nullptr;
  std::vector<uint8_t> rgba_;
  std::vector<uint8_t> rgb_;
  std::vector<Part> parts_;
  std::vector<float> floor_positions_, floor_colours_;
  std::array<double, 16> left_view_{}, right_view_{};
};

}  // namespace camera_bench
