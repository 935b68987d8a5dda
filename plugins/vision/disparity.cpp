#include "disparity.hpp"

#include <cmath>

namespace vision {

DisparityMatcher::DisparityMatcher(const DisparitySettings& settings) : settings_(settings) {
  settings_.max_disparity = std::max(16, (settings_.max_disparity + 15) / 16 * 16);
  const int b = settings_.block_size;
  sgbm_ = cv::StereoSGBM::create(
      0, settings_.max_disparity, b, 8 * b * b, 32 * b * b, 1, 0, settings_.uniqueness,
      settings_.speckle_window, settings_.speckle_range,
      settings_.three_way ? cv::StereoSGBM::MODE_SGBM_3WAY : cv::StereoSGBM::MODE_SGBM);
}

cv::Mat1f DisparityMatcher::compute(const cv::Mat1b& left_grey, const cv::Mat1b& right_grey) const {
  cv::Mat fixed_point;  // 16 x disparity, CV_16S
  sgbm_->compute(left_grey, right_grey, fixed_point);
  cv::Mat1f disparity;
  fixed_point.convertTo(disparity, CV_32F, 1.0 / 16.0);
  return disparity;
}

cv::Mat1b depth_discontinuities(const cv::Mat1f& disparity, double jump) {
  cv::Mat1b out(disparity.size(), uint8_t{0});
  const auto differs = [&](float a, float b) {
    return a >= 0 && b >= 0 && std::abs(a - b) >= jump;
  };
  for (int y = 0; y < disparity.rows; ++y) {
    for (int x = 0; x < disparity.cols; ++x) {
      const float d = disparity(y, x);
      if (d < 0) continue;
      if ((x + 1 < disparity.cols && differs(d, disparity(y, x + 1))) ||
          (y + 1 < disparity.rows && differs(d, disparity(y + 1, x))))
        out(y, x) = 255;
    }
  }
  return out;
}

cv::Mat1b disparity_picture(const cv::Mat1f& disparity, int max_disparity) {
  cv::Mat1b out(disparity.size(), uint8_t{0});
  for (int y = 0; y < disparity.rows; ++y)
    for (int x = 0; x < disparity.cols; ++x)
      if (disparity(y, x) > 0)
        out(y, x) = cv::saturate_cast<uint8_t>(255.0 * disparity(y, x) / max_disparity);
  return out;
}

}  // namespace vision
