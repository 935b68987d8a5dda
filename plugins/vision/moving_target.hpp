// The colour-tracking experiment's video, generated frame by frame: a green disc moving on a
// Lissajous path over a plain background. Positions are in the picture's own units (0-1).
#pragma once

#include <opencv2/core.hpp>

namespace vision {

struct MovingTargetSettings {
  cv::Size size{160, 120};           // picture, pixels
  cv::Vec3b background{70, 70, 80};  // RGB
  cv::Vec3b colour{30, 200, 60};     // RGB, the disc
  double radius = 0.08;              // of the picture's height
  double amplitude_x = 0.3,
         amplitude_y = 0.25;              // of the picture's width / height, about the centre
  double period_x = 6.0, period_y = 4.0;  // s
};

class MovingTarget {
 public:
  explicit MovingTarget(const MovingTargetSettings& settings) : settings_(settings) {}
  // The disc's centre at sim time t, 0-1 of the picture (x right, y down).
  cv::Point2d centre(double t) const;
  // The frame at sim time t (RGB).
  cv::Mat3b frame(double t) const;

 private:
  MovingTargetSettings settings_;
};

}  // namespace vision
