#include "screen_feed.hpp"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace camera_osmesa {

ScreenFeed ScreenFeed::still_image(const std::string& path) {
  ScreenFeed feed;
  feed.path_ = path;
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty())
    throw std::runtime_error("camera_osmesa: cannot read the screen image '" + path +
                             "' (missing file or an image format OpenCV does not know)");
  cv::cvtColor(bgr, feed.still_, cv::COLOR_BGR2RGB);
  return feed;
}

ScreenFeed ScreenFeed::video(const std::string& path) {
  ScreenFeed feed;
  feed.path_ = path;
  if (!feed.video_.open(path))
    throw std::runtime_error("camera_osmesa: cannot open the screen video '" + path + "'");
  feed.frames_per_second_ = feed.video_.get(cv::CAP_PROP_FPS);
  if (!(feed.frames_per_second_ > 0)) feed.frames_per_second_ = 25;
  return feed;
}

bool ScreenFeed::read_rgb(cv::Mat& rgb) {
  cv::Mat bgr;
  if (!video_.read(bgr)) {
    // Loop: start again from the first frame.
    video_.release();
    if (!video_.open(path_) || !video_.read(bgr)) return false;
  }
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return true;
}

std::optional<cv::Mat> ScreenFeed::frame_at(double t) {
  if (!still_.empty()) {
    if (still_shown_) return std::nullopt;
    still_shown_ = true;
    return still_;
  }
  const auto wanted = static_cast<long long>(std::floor(t * frames_per_second_)) + 1;
  if (frames_read_ >= wanted) return std::nullopt;
  cv::Mat rgb;
  while (frames_read_ < wanted) {
    if (!read_rgb(rgb))
      throw std::runtime_error("camera_osmesa: the screen video '" + path_ + "' has no frames");
    ++frames_read_;
  }
  return rgb;
}

}  // namespace camera_osmesa
