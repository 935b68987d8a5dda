#include "roundness.hpp"

#include <numbers>
#include <opencv2/imgproc.hpp>

namespace vision {

double roundness(const std::vector<cv::Point>& outline, double tolerance) {
  if (outline.size() < 3) return 0;
  std::vector<cv::Point> simplified;
  cv::approxPolyDP(outline, simplified, tolerance, true);
  const double perimeter = cv::arcLength(simplified, true);
  const double area = cv::contourArea(outline);
  if (perimeter <= 0) return 0;
  return std::min(1.0, 4 * std::numbers::pi * area / (perimeter * perimeter));
}

}  // namespace vision
