#include "object_finder.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "roundness.hpp"

namespace vision {

namespace {

bool touches_border(const std::vector<cv::Point>& outline, const cv::Size& size, int margin) {
  for (const cv::Point& p : outline)
    if (p.x < margin || p.y < margin || p.x >= size.width - margin || p.y >= size.height - margin)
      return true;
  return false;
}

double circular_mean_hue(const cv::Mat1f& hue, const cv::Mat1b& mask, const cv::Rect& box) {
  double s = 0, c = 0;
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x)
      if (mask(y, x)) {
        const double a = hue(y, x) * std::numbers::pi / 180.0;
        s += std::sin(a), c += std::cos(a);
      }
  double degrees = std::atan2(s, c) * 180.0 / std::numbers::pi;
  return degrees < 0 ? degrees + 360.0 : degrees;
}

}  // namespace

std::vector<FoundObject> find_objects(const cv::Mat1s& labels, const cv::Mat1f& hue,
                                      const cv::Mat1b& edges, size_t colour_count,
                                      const ObjectSettings& settings,
                                      const EdgeSettings& edge_settings) {
  std::vector<FoundObject> found;
  const cv::Mat open_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  cv::Mat1b mask;
  for (size_t k = 0; k < colour_count; ++k) {
    cv::compare(labels, static_cast<int>(k), mask, cv::CMP_EQ);
    if (cv::countNonZero(mask) < settings.min_area) continue;
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, open_kernel);
    std::vector<std::vector<cv::Point>> outlines;
    cv::findContours(mask, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    for (auto& outline : outlines) {
      const double area = cv::contourArea(outline);
      if (area < settings.min_area || area > settings.max_area) continue;
      FoundObject object;
      object.cut = touches_border(outline, labels.size(), settings.border_margin);
      if (object.cut && !edges.empty()) continue;
      if (!edges.empty()) {
        object.closure = check_closed(outline, edges, edge_settings);
        if (!object.closure.closed) continue;
      }
      object.colour = static_cast<int>(k);
      object.area = area;
      object.roundness = roundness(outline);
      const cv::Moments m = cv::moments(outline);
      object.centroid = {m.m10 / m.m00, m.m01 / m.m00};
      const cv::Rect box = cv::boundingRect(outline);
      cv::Mat1b blob(mask.size(), uint8_t{0});
      cv::drawContours(blob, std::vector<std::vector<cv::Point>>{outline}, 0, 255, cv::FILLED);
      cv::bitwise_and(blob, mask, blob);
      object.mean_hue = circular_mean_hue(hue, blob, box);
      object.outline = std::move(outline);
      found.push_back(std::move(object));
    }
  }
  return found;
}

}  // namespace vision
