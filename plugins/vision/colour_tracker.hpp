// Colour tracking over time: keeps attending one object of the asked colour class from frame to
// frame (the nearest in the image to where it was), and picks a new one (the largest) when it is
// lost or when the asked colour changes. Colour kAny attends any colour, kNone nothing. A hint
// (pixels) makes (re)acquiring take the object of that colour nearest to it instead of the largest,
// so that a caller can single out one of two objects of the same colour.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vision_pipeline.hpp"

namespace vision {

class ColourTracker {
 public:
  static constexpr int kAny = -1, kNone = -2;
  void attend(int colour, std::optional<cv::Point2d> hint = std::nullopt) {
    if (colour != colour_ || hint) last_ = hint;
    colour_ = colour;
  }
  // Index into objects of the attended one, or nothing.
  std::optional<size_t> update(const std::vector<SeenObject>& objects);

 private:
  int colour_ = kAny;
  std::optional<cv::Point2d> last_;
};

}  // namespace vision
