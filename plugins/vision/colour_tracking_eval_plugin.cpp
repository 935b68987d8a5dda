// colour_tracking_eval: the thesis's colour-tracking experiment. It plays a generated video of a
// moving green disc on an image port (`video_port`) that camera_osmesa shows on a screen in front
// of the robot, asks vision to attend `colour`, and measures how far the disc's true centre
// (from the screen's pose and size, the same values the camera plugin is given) is from the
// centre of each eye image while the head tracks it. Reports under metrics.<instance>; writes
// colour_tracking.csv and colour_tracking.png (error over time) into the output folder.
#include <algorithm>
#include <cmath>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "eval_scoring.hpp"
#include "moving_target.hpp"
#include "pose_math.hpp"

namespace {

using cubsim::Image;

vision::RigidTransform from_xyz_rpy(const std::vector<double>& v) {
  const double cr = std::cos(v[3]), sr = std::sin(v[3]), cp = std::cos(v[4]), sp = std::sin(v[4]),
               cy = std::cos(v[5]), sy = std::sin(v[5]);
  vision::RigidTransform t;  // R = Rz(yaw) Ry(pitch) Rx(roll), as links are placed
  t.rotation = cv::Matx33d(cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
                           sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,  //
                           -sp, cp * sr, cp * cr);
  t.translation = {v[0], v[1], v[2]};
  return t;
}

double off_centre_px(const Image& image, const cv::Vec3d& world) {
  const cv::Vec3d c = vision::from_pose(image.pose).inverse().apply(world);
  if (c[2] <= 0) return std::numeric_limits<double>::infinity();
  return std::hypot(image.fx * c[0] / c[2], image.fy * c[1] / c[2]);
}

class ColourTrackingEval : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    const std::string robot = param<std::string>("robot", "icub");
    const auto pose = required_param<std::vector<double>>("screen_pose");
    screen_size_ = param<std::vector<double>>("screen_size", {0.4, 0.3});
    if (pose.size() != 6)
      throw std::runtime_error("colour_tracking_eval: screen_pose needs x y z roll pitch yaw");
    if (screen_size_.size() != 2 || !(screen_size_[0] > 0 && screen_size_[1] > 0))
      throw std::runtime_error("colour_tracking_eval: screen_size needs width height > 0 (m)");
    screen_ = from_xyz_rpy(pose);
    colour_ = param<std::string>("colour", "green");
    start_ = param<double>("start", 2.0);
    vision::MovingTargetSettings video;
    video.period_x = param<double>("period_x", video.period_x);
    video.period_y = param<double>("period_y", video.period_y);
    if (!(video.period_x > 0 && video.period_y > 0))
      throw std::runtime_error("colour_tracking_eval: period_x and period_y must be > 0 s");
    target_ = std::make_unique<vision::MovingTarget>(video);
    video_ = output<Image>(param<std::string>("video_port", "/screen/video"));
    attend_ = output<cubsim::Text>("/vision/attend");
    left_ = input<Image>("/" + robot + "/cam/left");
    right_ = input<Image>("/" + robot + "/cam/right");
  }

  void step(double t, double) override {
    publish_frame(t);
    if (!asked_) attend_.publish(cubsim::Text{colour_}), asked_ = true;
    const auto left = left_.latest();
    const auto right = right_.latest();
    if (!left || !right || t < start_) return;
    // The disc where the images were taken (their stamp), not where it is now.
    const cv::Vec3d disc = disc_world(left->stamp);
    const double error =
        std::max(off_centre_px(left->payload, disc), off_centre_px(right->payload, disc));
    times_.push_back(t);
    errors_.push_back(error);
  }

  void stop() override {
    host().report("samples", static_cast<double>(errors_.size()));
    host().report("tracking_error_mean_px", mean(errors_));
    host().report("tracking_error_median_px", vision::quantile(errors_, 0.5));
    host().report("tracking_error_p95_px", vision::quantile(errors_, 0.95));
    host().report("tracking_error_max_px", vision::quantile(errors_, 1.0));
    write_csv();
    draw_plot();
  }

 private:
  static double mean(const std::vector<double>& v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  }

  cv::Vec3d disc_world(double t) const {
    const cv::Point2d c = target_->centre(t);
    // The picture's right is the screen's -y, its up the screen's +z.
    const cv::Vec3d local(0, (0.5 - c.x) * screen_size_[0], (0.5 - c.y) * screen_size_[1]);
    return screen_.apply(local);
  }

  void publish_frame(double t) {
    const cv::Mat3b frame = target_->frame(t);
    Image image;
    image.width = static_cast<uint32_t>(frame.cols),
    image.height = static_cast<uint32_t>(frame.rows);
    image.channels = 3;
    image.pixels.assign(frame.datastart, frame.dataend);
    video_.publish(image);
  }

  void write_csv() {
    std::ofstream csv(std::filesystem::path(host().output_dir()) / "colour_tracking.csv");
    csv << "t,error_px\n";
    for (size_t i = 0; i < errors_.size(); ++i) csv << times_[i] << "," << errors_[i] << "\n";
  }

  void draw_plot() {
    if (errors_.empty()) return;
    const int w = 640, h = 240, margin = 30;
    cv::Mat3b plot(h, w, cv::Vec3b(255, 255, 255));
    const double top = std::max(10.0, vision::quantile(errors_, 1.0));
    const double t0 = times_.front(), t1 = std::max(times_.back(), t0 + 1e-6);
    std::vector<cv::Point> line;
    for (size_t i = 0; i < errors_.size(); ++i)
      line.emplace_back(
          margin + static_cast<int>((w - 2 * margin) * (times_[i] - t0) / (t1 - t0)),
          h - margin - static_cast<int>((h - 2 * margin) * std::min(errors_[i], top) / top));
    cv::rectangle(plot, {margin, margin}, {w - margin, h - margin}, cv::Scalar(0, 0, 0));
    cv::polylines(plot, line, false, cv::Scalar(30, 140, 30), 1, cv::LINE_AA);
    cv::putText(plot,
                "tracking error (px, max " + std::to_string(static_cast<int>(top)) + ") over " +
                    std::to_string(static_cast<int>(t1 - t0)) + " s",
                {margin, margin - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
    cv::imwrite((std::filesystem::path(host().output_dir()) / "colour_tracking.png").string(),
                plot);
  }

  vision::RigidTransform screen_;
  std::vector<double> screen_size_;
  std::string colour_;
  double start_ = 2.0;
  std::unique_ptr<vision::MovingTarget> target_;
  cubsim::Output<Image> video_;
  cubsim::Output<cubsim::Text> attend_;
  cubsim::Input<Image> left_, right_;
  std::vector<double> times_, errors_;
  bool asked_ = false;
};

}  // namespace

CUBSIM_PLUGIN(ColourTrackingEval, "colour_tracking_eval", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "plays a moving green target on a screen and measures how well the gaze tracks it")
