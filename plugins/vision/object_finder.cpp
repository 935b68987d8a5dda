#include "object_finder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "roundness.hpp"

namespace vision {

namespace {

bool touches_border(const std::vector<cv::Point>& outline, const cv::Mat1b& valid, int margin) {
  for (const cv::Point& p : outline) {
    if (p.x < margin || p.y < margin || p.x >= valid.cols - margin || p.y >= valid.rows - margin)
      return true;
    // Rectification leaves a rim with no picture; an outline against it is cut off too.
    const cv::Rect around(p.x - margin, p.y - margin, 2 * margin + 1, 2 * margin + 1);
    cv::Mat1b window = valid(around);
    if (static_cast<size_t>(cv::countNonZero(window)) < window.total()) return true;
  }
  return false;
}

double circular_mean_hue(const cv::Mat1f& hue, const cv::Mat1b& mask) {
  double s = 0, c = 0;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask(y, x)) {
        const double a = hue(y, x) * std::numbers::pi / 180.0;
        s += std::sin(a), c += std::cos(a);
      }
  double degrees = std::atan2(s, c) * 180.0 / std::numbers::pi;
  return degrees < 0 ? degrees + 360.0 : degrees;
}

double median_disparity(const cv::Mat1f& disparity, const cv::Mat1b& mask) {
  std::vector<float> values;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask(y, x) && disparity(y, x) > 0) values.push_back(disparity(y, x));
  if (values.empty()) return -1;
  auto middle = values.begin() + static_cast<ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

std::vector<FoundObject> find_objects(const cv::Mat1s& labels, const cv::Mat1f& hue,
                                      const cv::Mat1b& valid, const cv::Mat1f& disparity,
                                      const cv::Mat1b& edges, size_t colour_count,
                                      const RectifiedGeometry& geometry,
                                      const ObjectSettings& settings,
                                      const EdgeSettings& edge_settings) {
  std::vector<FoundObject> found;
  const cv::Mat open_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  const int e = settings.interior_erosion;
  const cv::Mat erode_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * e + 1, 2 * e + 1});
  for (size_t k = 0; k < colour_count; ++k) {
    cv::Mat1b mask = (labels == static_cast<int>(k));
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, open_kernel);
    std::vector<std::vector<cv::Point>> outlines;
    cv::findContours(mask, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    for (auto& outline : outlines) {
      const double area = cv::contourArea(outline);
      if (area < settings.min_area || area > settings.max_area) continue;
      if (touches_border(outline, valid, settings.border_margin)) continue;
      FoundObject object;
      object.closure = check_closed(outline, edges, edge_settings);
      if (!object.closure.closed) continue;
      object.colour = static_cast<int>(k);
      object.area = area;
      object.roundness = roundness(outline);
      const cv::Moments m = cv::moments(outline);
      object.centroid = {m.m10 / m.m00, m.m01 / m.m00};
      cv::Mat1b blob(mask.size(), uint8_t{0});
      cv::drawContours(blob, std::vector<std::vector<cv::Point>>{outline}, 0, 255, cv::FILLED);
      cv::bitwise_and(blob, mask, blob);
      object.mean_hue = circular_mean_hue(hue, blob);
      cv::Mat1b interior;
      cv::erode(blob, interior, erode_kernel);
      object.disparity =
          median_disparity(disparity, cv::countNonZero(interior) > 0 ? interior : blob);
      if (object.disparity > 0) {
        const double surface = geometry.focal * geometry.baseline / object.disparity;
        const cv::Vec3d ray((object.centroid.x - geometry.principal.x) / geometry.focal,
                            (object.centroid.y - geometry.principal.y) / geometry.focal, 1.0);
        const double radius = std::sqrt(area / std::numbers::pi) * surface / geometry.focal;
        const cv::Vec3d on_surface = ray * surface;
        object.position_rectified =
            on_surface + cv::normalize(ray) * (settings.centre_depth_fraction * radius);
        object.depth = object.position_rectified[2];
      }
      object.outline = std::move(outline);
      found.push_back(std::move(object));
    }
  }
  return found;
}

}  // namespace vision
