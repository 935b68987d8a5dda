#include "vision_pipeline.hpp"

#include <cubsim/stage_clock.hpp>
#include <opencv2/imgproc.hpp>

namespace vision {

using cubsim::StageClock;

VisionPipeline::VisionPipeline(const PipelineSettings& settings)
    : settings_(settings), matcher_(settings.disparity) {}

// Both pixels of every pair of 4-neighbours whose labels differ are marked. Labels change
// rarely along a row, so the branch is well predicted and only the marks are written.
void mark_label_boundaries(const cv::Mat1s& labels, cv::Mat1b& marks) {
  CV_Assert(marks.size() == labels.size());
  for (int y = 0; y < labels.rows; ++y) {
    const int16_t* row = labels.ptr<int16_t>(y);
    const int16_t* below = y + 1 < labels.rows ? labels.ptr<int16_t>(y + 1) : nullptr;
    uint8_t* out = marks.ptr<uint8_t>(y);
    uint8_t* out_below = below ? marks.ptr<uint8_t>(y + 1) : nullptr;
    for (int x = 0; x < labels.cols; ++x) {
      const int16_t here = row[x];
      if (x + 1 < labels.cols && row[x + 1] != here) out[x] = out[x + 1] = 255;
      if (below && below[x] != here) out[x] = out_below[x] = 255;
    }
  }
}

cv::Mat1b label_boundaries(const cv::Mat1s& labels) {
  cv::Mat1b out(labels.size(), uint8_t{0});
  mark_label_boundaries(labels, out);
  return out;
}

StereoFrame VisionPipeline::process(const cv::Mat3b& left, const cv::Mat3b& right,
                                    const PinholeCamera& left_camera,
                                    const PinholeCamera& right_camera) {
  StereoFrame frame;
  frame.left = left;
  StageClock clock(frame.stage_ms);
  cv::Mat1b left_grey, right_grey;
  cv::cvtColor(left, left_grey, cv::COLOR_RGB2GRAY);
  if (settings_.dense_disparity) {
    cv::cvtColor(right, right_grey, cv::COLOR_RGB2GRAY);
    rectifier_.update(left_camera, right_camera);
    cv::Mat left_rectified, right_rectified;
    rectifier_.rectify(left_grey, right_grey, left_rectified, right_rectified);
    clock.lap("rectify");
    frame.disparity = matcher_.compute(left_rectified, right_rectified);
    clock.lap("disparity");
    frame.discontinuities = rectifier_.to_original_left(
        depth_discontinuities(frame.disparity, settings_.disparity.discontinuity_jump));
  }

  cv::Mat1f hue;
  frame.labels = classify_pixels(left, settings_.colours, &hue);
  const cv::Mat1s right_labels = classify_pixels(right, settings_.colours);
  clock.lap("colour");

  frame.edges = edge_map(left_grey, frame.discontinuities, settings_.edges);
  mark_label_boundaries(frame.labels, frame.edges);
  clock.lap("edges");

  std::vector<FoundObject> found = find_objects(
      frame.labels, hue, frame.edges, settings_.colours.size(), settings_.objects, settings_.edges);
  // The right eye's blobs are only matched against: their hue is not needed.
  const std::vector<FoundObject> right_found =
      find_objects(right_labels, cv::Mat1f(), cv::Mat1b(), settings_.colours.size(),
                   settings_.objects, settings_.edges);
  triangulate_objects(found, right_found, left_camera, right_camera, settings_.matching);
  for (FoundObject& f : found) {
    SeenObject seen;
    seen.image = f.centroid;
    seen.world = f.world;
    seen.found = std::move(f);
    frame.objects.push_back(std::move(seen));
  }
  clock.lap("objects");
  return frame;
}

cv::Mat3b masks_picture(const StereoFrame& frame) {
  cv::Mat3b picture = frame.left / 3;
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
