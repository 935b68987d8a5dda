// The seven features of the attended object that goal selection takes, each scaled to 0-1
// (README.md, "/vision/attention", defines them).
#pragma once

#include <array>
#include <string>

#include "vision_pipeline.hpp"

namespace vision {

inline constexpr std::array<const char*, 7> kAttentionNames{
    "image_x", "image_y", "depth", "hue", "roundness", "object_count", "area"};

std::array<double, 7> attention_features(const SeenObject& object, const cv::Size& image,
                                         size_t object_count, double max_depth, int max_objects);

}  // namespace vision
