#include "moving_target.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace vision {

cv::Point2d MovingTarget::centre(double t) const {
  const double w = 2 * std::numbers::pi;
  return {0.5 + settings_.amplitude_x * std::sin(w * t / settings_.period_x),
          0.5 + settings_.amplitude_y * std::sin(w * t / settings_.period_y)};
}

cv::Mat3b MovingTarget::frame(double t) const {
  cv::Mat3b picture(settings_.size, settings_.background);
  const cv::Point2d c = centre(t);
  const int shift = 4;  // sub-pixel drawing
  const cv::Point at(static_cast<int>(std::lround(c.x * settings_.size.width * (1 << shift))),
                     static_cast<int>(std::lround(c.y * settings_.size.height * (1 << shift))));
  const int radius =
      static_cast<int>(std::lround(settings_.radius * settings_.size.height * (1 << shift)));
  const cv::Vec3b& k = settings_.colour;
  cv::circle(picture, at, radius, cv::Scalar(k[0], k[1], k[2]), cv::FILLED, cv::LINE_AA, shift);
  return picture;
}

}  // namespace vision
