// HSV colour classes: each colour is a hue interval (degrees, may wrap through 0) with minimum
// and maximum saturation and value (0-1). A pixel belongs to the first class whose ranges hold it.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vision {

struct ColourClass {
  std::string name;
  double hue_low = 0, hue_high = 360;  // degrees; low > high means the interval wraps through 0
  double saturation_low = 0, saturation_high = 1;
  double value_low = 0, value_high = 1;

  bool holds(double hue, double saturation, double value) const;
};

// "h_low h_high s_low s_high v_low v_high"; throws with the colour's name if malformed.
ColourClass parse_colour_class(const std::string& name, const std::vector<double>& ranges);

// The built-in ranges for red, green, blue and yellow under white light.
std::vector<ColourClass> default_colour_classes();

// Per pixel of an RGB image: the index of its colour class, or -1. hue_out gets hue in degrees.
cv::Mat1s classify_pixels(const cv::Mat3b& rgb, const std::vector<ColourClass>& classes,
                          cv::Mat1f* hue_out = nullptr);

}  // namespace vision
