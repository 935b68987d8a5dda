#include "object_finder.hpp"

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

// Per colour class: how many pixels it labels and the box holding them, from one pass over the
// labels (instead of a full-image mask per class).
struct ClassExtent {
  int pixels = 0;
  int x0 = INT_MAX, y0 = INT_MAX, x1 = -1, y1 = -1;  // inclusive
};

std::vector<ClassExtent> class_extents(const cv::Mat1s& labels, size_t colour_count) {
  std::vector<ClassExtent> extents(colour_count);
  for (int y = 0; y < labels.rows; ++y) {
    const int16_t* row = labels.ptr<int16_t>(y);
    for (int x = 0; x < labels.cols; ++x) {
      const int k = row[x];
      if (k < 0 || static_cast<size_t>(k) >= colour_count) continue;
      ClassExtent& e = extents[static_cast<size_t>(k)];
      ++e.pixels;
      e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x);
      e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
    }
  }
  return extents;
}

// The class's box grown by two pixels (within the image): the 3x3 opening and the contour
// tracing see there exactly what they see in the whole image, which is empty beyond the box.
cv::Rect working_region(const ClassExtent& e, const cv::Size& size) {
  constexpr int kPad = 2;
  const int x0 = std::max(0, e.x0 - kPad), y0 = std::max(0, e.y0 - kPad);
  const int x1 = std::min(size.width - 1, e.x1 + kPad), y1 = std::min(size.height - 1, e.y1 + kPad);
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace

std::vector<FoundObject> find_objects(const cv::Mat1s& labels, const cv::Mat1f& hue,
                                      const cv::Mat1b& edges, size_t colour_count,
                                      const ObjectSettings& settings,
                                      const EdgeSettings& edge_settings) {
  std::vector<FoundObject> found;
  const cv::Mat open_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  const std::vector<ClassExtent> extents = class_extents(labels, colour_count);
  cv::Mat1b mask;
  for (size_t k = 0; k < colour_count; ++k) {
    if (extents[k].pixels < settings.min_area) continue;
    // Only the region holding the class is worked on: a mask of its own (not a view into a
    // whole-image one, whose neighbouring pixels the filters would read).
    const cv::Rect region = working_region(extents[k], labels.size());
    cv::compare(labels(region), static_cast<int>(k), mask, cv::CMP_EQ);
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
