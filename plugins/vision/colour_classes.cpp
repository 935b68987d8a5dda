#include "colour_classes.hpp"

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

cv::Mat1s classify_pixels(const cv::Mat3b& rgb, const std::vector<ColourClass>& classes,
                          cv::Mat1f* hue_out) {
  cv::Mat3f rgb_float;
  rgb.convertTo(rgb_float, CV_32F, 1.0 / 255.0);
  cv::Mat3f hsv;  // float HSV: hue 0-360, saturation and value 0-1
  cv::cvtColor(rgb_float, hsv, cv::COLOR_RGB2HSV);
  cv::Mat1s labels(rgb.size(), int16_t{-1});
  if (hue_out) hue_out->create(rgb.size());
  for (int y = 0; y < hsv.rows; ++y) {
    for (int x = 0; x < hsv.cols; ++x) {
      const cv::Vec3f p = hsv(y, x);
      if (hue_out) (*hue_out)(y, x) = p[0];
      for (size_t k = 0; k < classes.size(); ++k) {
        if (classes[k].holds(p[0], p[1], p[2])) {
          labels(y, x) = static_cast<int16_t>(k);
          break;
        }
      }
    }
  }
  return labels;
}

}  // namespace vision
