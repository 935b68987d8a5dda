// Edge segmentation: intensity edges (Canny) joined with the depth discontinuities, and the test
// that an outline is a closed contour of that edge map. Walking along an outline, the points
// with an edge pixel next to them form the edge curve; where the curve breaks, its two ends must
// lie inside one closing_window x closing_window square, or the outline is not closed and is not
// an object.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace vision {

struct EdgeSettings {
  double canny_low = 30, canny_high = 90;
  int closing_window = 5;  // pixels: both ends of a break inside one such square
};

cv::Mat1b edge_map(const cv::Mat1b& grey, const cv::Mat1b& discontinuities,
                   const EdgeSettings& settings);

struct ClosureCheck {
  bool closed = false;
  double edge_support = 0;  // fraction of outline points next to an edge pixel
  int widest_break = 0;     // Chebyshev distance between the ends of the widest break, pixels
};

// outline: an ordered closed chain of pixels (e.g. from findContours, CHAIN_APPROX_NONE).
ClosureCheck check_closed(const std::vector<cv::Point>& outline, const cv::Mat1b& edges,
                          const EdgeSettings& settings);

}  // namespace vision
