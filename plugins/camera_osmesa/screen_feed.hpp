// Pictures for the screen from a file: a still image (any format OpenCV reads) or a video
// played in sim time and looped.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>

namespace camera_osmesa {

class ScreenFeed {
 public:
  // Throws with the path when the file cannot be read.
  static ScreenFeed still_image(const std::string& path);
  static ScreenFeed video(const std::string& path);

  // The picture (RGB) to show at sim time t when it differs from the one shown before.
  std::optional<cv::Mat> frame_at(double t);

 private:
  ScreenFeed() = default;
  bool read_rgb(cv::Mat& rgb);

  std::string path_;
  cv::Mat still_;
  bool still_shown_ = false;
  cv::VideoCapture video_;
  double frames_per_second_ = 0;
  long long frames_read_ = 0;
};

}  // namespace camera_osmesa
