#include "osmesa_context.hpp"

#include <cstdlib>
#include <stdexcept>

namespace camera_osmesa {

OsmesaContext::OsmesaContext() {
  // llvmpipe's worker threads cost more than they give for two small eye images.
  setenv("LP_NUM_THREADS", "0", 0);
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_ == nullptr)
    throw std::runtime_error(
        "camera_osmesa: OSMesaCreateContextExt failed (is Mesa's libOSMesa installed?)");
}

OsmesaContext::~OsmesaContext() {
  OSMesaDestroyContext(context_);
}

void OsmesaContext::draw_into(std::vector<uint8_t>& rgba, int width, int height) {
  rgba.resize(static_cast<size_t>(width) * height * 4);
  if (current_ == rgba.data() && width_ == width && height_ == height) return;
  if (!OSMesaMakeCurrent(context_, rgba.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("camera_osmesa: OSMesaMakeCurrent failed for a " +
                             std::to_string(width) + "x" + std::to_string(height) + " image");
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  current_ = rgba.data();
  width_ = width;
  height_ = height;
}

}  // namespace camera_osmesa
