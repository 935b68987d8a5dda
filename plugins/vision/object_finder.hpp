// Finds the objects of a rectified left image: blobs of one colour class whose outline is a
// closed contour of the edge map, with their roundness, mean hue, and depth and 3-D position
// from the dense disparity.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "colour_classes.hpp"
#include "edge_segmentation.hpp"

namespace vision {

struct ObjectSettings {
  double min_area = 25;      // pixels
  double max_area = 20000;   // pixels
  int border_margin = 2;     // an outline this close to the image border is cut off: not closed
  int interior_erosion = 2;  // pixels dropped from the blob's rim before taking its disparity
  // The centre of a convex object lies behind the median visible surface by about this fraction
  // of its apparent radius (2/3 for a sphere: the mean height of a hemisphere over its disc).
  double centre_depth_fraction = 2.0 / 3.0;
};

struct FoundObject {
  int colour = -1;  // index into the colour classes
  double mean_hue = 0;
  double area = 0;  // pixels, outline polygon
  double roundness = 0;
  cv::Point2d centroid;          // rectified left image, pixels
  double disparity = -1;         // median over the blob's interior, pixels; < 0 unknown
  double depth = 0;              // camera z of the object centre, m (rectified left frame)
  cv::Vec3d position_rectified;  // centre in the rectified left camera frame, m
  ClosureCheck closure;
  std::vector<cv::Point> outline;
};

struct RectifiedGeometry {
  double focal = 0, baseline = 0;
  cv::Point2d principal;
};

std::vector<FoundObject> find_objects(const cv::Mat1s& labels, const cv::Mat1f& hue,
                                      const cv::Mat1b& valid, const cv::Mat1f& disparity,
                                      const cv::Mat1b& edges, size_t colour_count,
                                      const RectifiedGeometry& geometry,
                                      const ObjectSettings& settings,
                                      const EdgeSettings& edge_settings);

}  // namespace vision
