// Dense disparity of a rectified pair by semi-global block matching (OpenCV's StereoSGBM, whose
// pixel cost is the Birchfield-Tomasi sampling-insensitive dissimilarity), and the depth
// discontinuities: pixels where the disparity changes by at least `jump` levels to a neighbour.
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace vision {

struct DisparitySettings {
  int max_disparity = 96;  // rounded up to a multiple of 16
  int block_size = 5;
  int uniqueness = 5;
  int speckle_window = 60;
  int speckle_range = 2;
  double discontinuity_jump = 2.0;  // disparity levels
  // Aggregate the matching cost along 3 directions instead of 5 (OpenCV's SGBM_3WAY): about half
  // the time, the same Birchfield-Tomasi cost.
  bool three_way = true;
};

class DisparityMatcher {
 public:
  explicit DisparityMatcher(const DisparitySettings& settings);
  // Disparity in pixels (float); invalid pixels are < 0.
  cv::Mat1f compute(const cv::Mat1b& left_grey, const cv::Mat1b& right_grey) const;
  const DisparitySettings& settings() const { return settings_; }

 private:
  DisparitySettings settings_;
  cv::Ptr<cv::StereoSGBM> sgbm_;
};

// 255 where a valid disparity differs from a valid 4-neighbour's by >= jump.
cv::Mat1b depth_discontinuities(const cv::Mat1f& disparity, double jump);

// An 8-bit picture of a disparity map for the debug port (invalid = 0).
cv::Mat1b disparity_picture(const cv::Mat1f& disparity, int max_disparity);

}  // namespace vision
