#include "attention_features.hpp"

#include <algorithm>

namespace vision {

std::array<double, 7> attention_features(const SeenObject& object, const cv::Size& image,
                                         size_t object_count, double max_depth, int max_objects) {
  const auto unit = [](double v) { return std::clamp(v, 0.0, 1.0); };
  const double pixels = static_cast<double>(image.area());
  return {
      unit(object.image.x / image.width),   unit(object.image.y / image.height),
      unit(object.found.depth / max_depth), unit(object.found.mean_hue / 360.0),
      unit(object.found.roundness),         unit(static_cast<double>(object_count) / max_objects),
      unit(object.found.area / pixels)};
}

}  // namespace vision
