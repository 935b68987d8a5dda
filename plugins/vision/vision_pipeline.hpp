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
#include "stereo_match.hpp"
#include "stereo_rectifier.hpp"

namespace vision {

struct PipelineSettings {
  DisparitySettings disparity;
  EdgeSettings edges;
  ObjectSettings objects;
  MatchSettings matching;
  bool dense_disparity =
      true;  // false: no SGBM, no depth discontinuities (objects still get depth)
  std::vector<ColourClass> colours = default_colour_classes();
};

struct SeenObject {
  FoundObject found;
  cv::Point2d image;  // original left image, pixels
  cv::Vec3d world;    // centre, world frame, m
};

// Pixels where the colour label changes to a neighbour's (right or below), one of them a class:
// the colour regions' own boundaries, so that an object whose luminance matches its background
// still has a closed outline.
cv::Mat1b label_boundaries(const cv::Mat1s& labels);
// The same boundaries marked (255) into an image of the labels' size that already holds others.
void mark_label_boundaries(const cv::Mat1s& labels, cv::Mat1b& marks);

struct StereoFrame {
  std::vector<SeenObject> objects;
  cv::Mat3b left;                          // the original left image
  cv::Mat1f disparity;                     // rectified left frame (empty without dense disparity)
  cv::Mat1b discontinuities, edges;        // original left frame
  cv::Mat1s labels;                        // original left frame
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

// The debug pictures: colour-class masks in their class colours over the left image, with the
// outlines of the accepted objects in white.
cv::Mat3b masks_picture(const StereoFrame& frame);

}  // namespace vision
