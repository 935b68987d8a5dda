#include "object_finder.hpp"

#include <algorithm>
#include <array>
#include <climits>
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

// The sine and cosine of the hues classify_pixels gives (its 256 codes of 360/256 degrees), so
// that a blob's mean costs no trigonometry per pixel; any other hue is computed as it comes.
struct HueCircle {
  static constexpr float kStep = 360.0f / 256.0f;  // exact in float, as are its multiples
  std::array<double, 256> sin{}, cos{};
  HueCircle() {
    for (size_t h = 0; h < 256; ++h) {
      const double a =
          static_cast<float>(static_cast<double>(h) * kStep) * std::numbers::pi / 180.0;
      sin[h] = std::sin(a), cos[h] = std::cos(a);
    }
  }
  void add(float hue, double& s, double& c) const {
    const float code = hue / kStep;
    const int h = static_cast<int>(code);
    if (h >= 0 && h < 256 && static_cast<float>(h) == code) {
      s += sin[static_cast<size_t>(h)], c += cos[static_cast<size_t>(h)];
      return;
    }
    const double a = hue * std::numbers::pi / 180.0;
    s += std::sin(a), c += std::cos(a);
  }
};

// blob covers box (its pixel (0, 0) is the box's corner).
double circular_mean_hue(const cv::Mat1f& hue, const cv::Mat1b& blob, const cv::Rect& box) {
  static const HueCircle circle;
  double s = 0, c = 0;
  for (int y = 0; y < box.height; ++y)
    for (int x = 0; x < box.width; ++x)
      if (blob(y, x)) circle.add(hue(box.y + y, box.x + x), s, c);
  double degrees = std::atan2(s, c) * 180.0 / std::numbers::pi;
  return degrees < 0 ? degrees + 360.0 : degrees;
}

// The box holding a mask's pixels grown by two pixels (within the image): the 3x3 opening and the
// contour tracing see there exactly what they see in the whole image, which is empty beyond it.
cv::Rect working_region(const cv::Mat1b& mask) {
  constexpr int kPad = 2;
  const cv::Rect box = cv::boundingRect(mask);
  const cv::Rect grown(box.x - kPad, box.y - kPad, box.width + 2 * kPad, box.height + 2 * kPad);
  return grown & cv::Rect(0, 0, mask.cols, mask.rows);
}

}  // namespace

std::vector<FoundObject> find_objects(const cv::Mat1s& labels, const cv::Mat1f& hue,
                                      const cv::Mat1b& edges, size_t colour_count,
                                      const ObjectSettings& settings,
                                      const EdgeSettings& edge_settings) {
  std::vector<FoundObject> found;
  const cv::Mat open_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  cv::Mat1b class_pixels, mask;
  for (size_t k = 0; k < colour_count; ++k) {
    cv::compare(labels, static_cast<int>(k), class_pixels, cv::CMP_EQ);
    if (cv::countNonZero(class_pixels) < settings.min_area) continue;
    // The opening and the contours are worked out in the region holding the class only, on a
    // copy of its own (a view into the whole mask would let the filters read its neighbours).
    const cv::Rect region = working_region(class_pixels);
    class_pixels(region).copyTo(mask);
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, open_kernel);
    std::vector<std::vector<cv::Point>> outlines;
    cv::findContours(mask, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, region.tl());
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
      // The blob is drawn within the outline's box only: the rest of it would be empty.
      const cv::Rect box = cv::boundingRect(outline);
      cv::Mat1b blob(box.size(), uint8_t{0});
      cv::drawContours(blob, std::vector<std::vector<cv::Point>>{outline}, 0, 255, cv::FILLED,
                       cv::LINE_8, cv::noArray(), INT_MAX, -box.tl());
      cv::bitwise_and(blob, mask(box - region.tl()), blob);
      object.mean_hue = hue.empty() ? 0.0 : circular_mean_hue(hue, blob, box);
      object.outline = std::move(outline);
      found.push_back(std::move(object));
    }
  }
  return found;
}

}  // namespace vision
