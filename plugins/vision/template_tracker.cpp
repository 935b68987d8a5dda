#include "template_tracker.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace vision {

TemplateTracker::TemplateTracker(const cv::Mat1b& picture)
    : TemplateTracker(picture, {1.0}, {0.0}) {}

TemplateTracker::TemplateTracker(const cv::Mat1b& picture, const std::vector<double>& scales,
                                 const std::vector<double>& angles_degrees) {
  if (picture.empty()) throw std::runtime_error("template tracker: empty template picture");
  const cv::Scalar mean = cv::mean(picture);
  for (double scale : scales) {
    for (double angle : angles_degrees) {
      const double a = angle * CV_PI / 180.0;
      const double w = picture.cols * scale, h = picture.rows * scale;
      const cv::Size bounds(
          static_cast<int>(std::ceil(std::abs(w * std::cos(a)) + std::abs(h * std::sin(a)))),
          static_cast<int>(std::ceil(std::abs(w * std::sin(a)) + std::abs(h * std::cos(a)))));
      cv::Mat transform =
          cv::getRotationMatrix2D({picture.cols / 2.0f, picture.rows / 2.0f}, angle, scale);
      transform.at<double>(0, 2) += bounds.width / 2.0 - picture.cols / 2.0;
      transform.at<double>(1, 2) += bounds.height / 2.0 - picture.rows / 2.0;
      cv::Mat1b warped;
      cv::warpAffine(picture, warped, transform, bounds, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                     mean);
      if (warped.cols >= 4 && warped.rows >= 4) set_.push_back({warped, scale, angle});
    }
  }
  if (set_.empty())
    throw std::runtime_error("template tracker: every scaled template is too small");
}

TemplateMatch TemplateTracker::match(const cv::Mat1b& image, double min_score) const {
  TemplateMatch best;
  for (const Entry& entry : set_) {
    if (entry.picture.cols > image.cols || entry.picture.rows > image.rows) continue;
    cv::Mat1f scores;
    cv::matchTemplate(image, entry.picture, scores, cv::TM_CCOEFF_NORMED);
    double max_value = 0;
    cv::Point at;
    cv::minMaxLoc(scores, nullptr, &max_value, nullptr, &at);
    if (max_value > best.score) {
      best.score = max_value;
      best.centre = {at.x + entry.picture.cols / 2.0 - 0.5, at.y + entry.picture.rows / 2.0 - 0.5};
      best.scale = entry.scale;
      best.angle = entry.angle;
    }
  }
  best.found = best.score >= min_score;
  return best;
}

}  // namespace vision
