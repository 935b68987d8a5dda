// An offscreen OpenGL context (OSMesa, software rendering: no display, no GPU) drawing into
// caller-owned RGBA buffers whose rows run top to bottom, as images do.
#pragma once

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace camera_osmesa {

class OsmesaContext {
 public:
  OsmesaContext();
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes the context draw into `rgba` (resized to width x height x 4); skips the switch when
  // the buffer is already the current one.
  void draw_into(std::vector<uint8_t>& rgba, int width, int height);

 private:
  OSMesaContext context_ = nullptr;
  const uint8_t* current_ = nullptr;
  int width_ = 0, height_ = 0;
};

}  // namespace camera_osmesa
