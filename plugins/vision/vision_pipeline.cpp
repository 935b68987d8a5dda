#include "vision_pipeline.hpp"

#include <chrono>
#include <opencv2/imgproc.hpp>

namespace vision {

namespace {
class StageClock {
 public:
  explicit StageClock(std::map<std::string, double>& out) : out_(out) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    out_[stage] = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
  }

 private:
  std::map<std::string, double>& out_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};
}  // namespace

VisionPipeline::VisionPipeline(const PipelineSettings& settings)
    : settings_(settings), matcher_(settings.disparity) {}

StereoFrame VisionPipeline::process(const cv::Mat3b& left, const cv::Mat3b& right,
                                    const PinholeCamera& left_camera,
                                    const PinholeCamera& right_camera) {
  StereoFrame frame;
  StageClock clock(frame.stage_ms);
  rectifier_.update(left_camera, right_camera);
  cv::Mat left_rectified, right_rectified;
  rectifier_.rectify(left, right, left_rectified, right_rectified);
  cv::Mat1b valid, all_set(left.size(), uint8_t{255}), unused;
  rectifier_.rectify(all_set, all_set, valid, unused);
  frame.left_rectified = left_rectified;
  clock.lap("rectify");

  cv::Mat1b left_grey, right_grey;
  cv::cvtColor(left_rectified, left_grey, cv::COLOR_RGB2GRAY);
  cv::cvtColor(right_rectified, right_grey, cv::COLOR_RGB2GRAY);
  frame.disparity = matcher_.compute(left_grey, right_grey);
  clock.lap("disparity");

  frame.discontinuities =
      depth_discontinuities(frame.disparity, settings_.disparity.discontinuity_jump);
  frame.edges = edge_map(left_grey, frame.discontinuities, settings_.edges);
  clock.lap("edges");

  cv::Mat1f hue;
  frame.labels = classify_pixels(frame.left_rectified, settings_.colours, &hue);
  clock.lap("colour");

  const RectifiedGeometry geometry{rectifier_.focal(), rectifier_.baseline(),
                                   rectifier_.principal_point()};
  std::vector<FoundObject> found =
      find_objects(frame.labels, hue, valid, frame.disparity, frame.edges, settings_.colours.size(),
                   geometry, settings_.objects, settings_.edges);
  for (FoundObject& f : found) {
    SeenObject seen;
    seen.image = rectifier_.rectified_to_original(f.centroid);
    seen.world =
        f.disparity > 0 ? rectifier_.rectified_to_world(f.position_rectified) : cv::Vec3d(0, 0, 0);
    seen.found = std::move(f);
    frame.objects.push_back(std::move(seen));
  }
  clock.lap("objects");
  return frame;
}

cv::Mat3b masks_picture(const StereoFrame& frame) {
  cv::Mat3b picture = frame.left_rectified / 3;
  const cv::Vec3b shades[] = {{230, 40, 40}, {230, 220, 40}, {40, 200, 60},
                              {40, 70, 230}, {200, 60, 200}, {60, 200, 200}};
  for (int y = 0; y < picture.rows; ++y)
    for (int x = 0; x < picture.cols; ++x) {
      const int k = frame.labels(y, x);
      if (k >= 0) picture(y, x) = shades[static_cast<size_t>(k) % 6];
    }
  for (const SeenObject& o : frame.objects)
    cv::drawContours(picture, std::vector<std::vector<cv::Point>>{o.found.outline}, 0,
                     cv::Scalar(255, 255, 255), 1);
  return picture;
}

}  // namespace vision
