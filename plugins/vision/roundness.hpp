// Roundness of an outline, 4 pi area / perimeter^2: 1 for a disc, pi/4 for a square, less for
// long shapes. The perimeter is measured on the outline simplified to within `tolerance` pixels,
// so that the staircase of a digital outline does not count as length.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace vision {

double roundness(const std::vector<cv::Point>& outline, double tolerance = 0.7);

}  // namespace vision
