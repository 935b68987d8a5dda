#include "colour_classes.hpp"

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace vision {

bool ColourClass::holds(double hue, double saturation, double value) const {
  const bool hue_in = hue_low <= hue_high ? (hue >= hue_low && hue <= hue_high)
                                          : (hue >= hue_low || hue <= hue_high);
  return hue_in && saturation >= saturation_low && saturation <= saturation_high &&
         value >= value_low && value <= value_high;
}

ColourClass parse_colour_class(const std::string& name, const std::vector<double>& ranges) {
  if (ranges.size() != 6)
    throw std::runtime_error("colour '" + name +
                             "' needs six numbers: hue_low hue_high (degrees) saturation_low "
                             "saturation_high value_low value_high (0-1)");
  ColourClass c;
  c.name = name;
  c.hue_low = ranges[0], c.hue_high = ranges[1];
  c.saturation_low = ranges[2], c.saturation_high = ranges[3];
  c.value_low = ranges[4], c.value_high = ranges[5];
  return c;
}

std::vector<ColourClass> default_colour_classes() {
  return {{"red", 345, 12, 0.5, 1, 0.15, 1},
          {"yellow", 45, 70, 0.5, 1, 0.15, 1},
          {"green", 90, 160, 0.45, 1, 0.12, 1},
          {"blue", 200, 250, 0.5, 1, 0.12, 1}};
}

namespace {
// One class in the 8-bit HSV of OpenCV's full-range conversion (hue 0-255 for 0-360 degrees):
// a table of the hue codes it takes and its saturation and value bounds.
struct ByteRanges {
  std::array<bool, 256> hue{};
  int saturation_low = 0, saturation_high = 255, value_low = 0, value_high = 255;
};

ByteRanges byte_ranges(const ColourClass& c) {
  ByteRanges r;
  for (int h = 0; h < 256; ++h) {
    const double degrees = h * 360.0 / 256.0;
    r.hue[static_cast<size_t>(h)] = c.holds(degrees, c.saturation_low, c.value_low);
  }
  const auto code = [](double unit) { return static_cast<int>(std::lround(unit * 255.0)); };
  r.saturation_low = code(c.saturation_low), r.saturation_high = code(c.saturation_high);
  r.value_low = code(c.value_low), r.value_high = code(c.value_high);
  return r;
}
}  // namespace

cv::Mat1s classify_pixels(const cv::Mat3b& rgb, const std::vector<ColourClass>& classes,
                          cv::Mat1f* hue_out) {
  // 8-bit HSV: about ten times cheaper than float HSV, and hue steps of 1.4 degrees are far
  // finer than any class's range.
  cv::Mat3b hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV_FULL);
  std::vector<ByteRanges> ranges;
  for (const ColourClass& c : classes) ranges.push_back(byte_ranges(c));
  // Most pixels (table, floor, robot) have a hue no class takes: one look-up rejects them.
  std::array<bool, 256> any_class{};
  std::array<float, 256> degrees{};
  for (size_t h = 0; h < 256; ++h) {
    for (const ByteRanges& r : ranges) any_class[h] = any_class[h] || r.hue[h];
    degrees[h] = static_cast<float>(static_cast<double>(h) * (360.0 / 256.0));
  }
  cv::Mat1s labels(rgb.size(), int16_t{-1});
  if (hue_out) hue_out->create(rgb.size());
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    int16_t* label = labels.ptr<int16_t>(y);
    float* hue = hue_out ? hue_out->ptr<float>(y) : nullptr;
    for (int x = 0; x < hsv.cols; ++x) {
      const int h = row[x][0], s = row[x][1], v = row[x][2];
      if (hue) hue[x] = degrees[static_cast<size_t>(h)];
      if (!any_class[static_cast<size_t>(h)]) continue;
      for (size_t k = 0; k < ranges.size(); ++k) {
        const ByteRanges& r = ranges[k];
        if (r.hue[static_cast<size_t>(h)] && s >= r.saturation_low && s <= r.saturation_high &&
            v >= r.value_low && v <= r.value_high) {
          label[x] = static_cast<int16_t>(k);
          break;
        }
      }
    }
  }
  return labels;
}

}  // namespace vision
