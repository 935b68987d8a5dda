// One stereo frame through the whole pipeline: rectification, SGBM disparity, depth
// discontinuities, edges, HSV colour classes, closed-contour objects with roundness and 3-D
// position. Each stage is timed.
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "colour_classes.hpp"
#include "disparity.hpp"
#include "edge_segmentation.hpp"
#include "object_finder.hpp"
#include "stereo_rectifier.hpp"

namespace vision {

struct PipelineSettings {
  DisparitySettings disparity;
  EdgeSettings edges;
  ObjectSettings objects;
  std::vector<ColourClass> colours = default_colour_classes();
};

struct SeenObject {
  FoundObject found;
  cv::Point2d image;  // original left image, pixels
  cv::Vec3d world;    // centre, world frame, m
};

struct StereoFrame {
  std::vector<SeenObject> objects;
  cv::Mat3b left_rectified;
  cv::Mat1f disparity;
  cv::Mat1b discontinuities, edges;
  cv::Mat1s labels;
  std::map<std::string, double> stage_ms;  // stage name -> milliseconds
};

class VisionPipeline {
 public:
  explicit VisionPipeline(const PipelineSettings& settings);
  StereoFrame process(const cv::Mat3b& left, const cv::Mat3b& right,
                      const PinholeCamera& left_camera, const PinholeCamera& right_camera);
  const PipelineSettings& settings() const { return settings_; }
  const StereoRectifier& rectifier() const { return rectifier_; }

 private:
  PipelineSettings settings_;
  DisparityMatcher matcher_;
  StereoRectifier rectifier_;
};

// The debug pictures: colour-class masks in their class colours over the rectified image, with the
// outlines of the accepted objects in white.
cv::Mat3b masks_picture(const StereoFrame& frame);

}  // namespace vision
