// Finds the objects of one eye image: blobs of one colour class whose outline is a closed contour
// of the edge map and not cut by the image border, with their area, roundness, centroid and mean
// hue.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "colour_classes.hpp"
#include "edge_segmentation.hpp"

namespace vision {

struct ObjectSettings {
  double min_area = 25;     // pixels
  double max_area = 20000;  // pixels
  int border_margin = 2;    // an outline this close to the image border is cut off: not closed
};

struct FoundObject {
  int colour = -1;  // index into the colour classes
  double mean_hue = 0;
  double area = 0;  // pixels, outline polygon
  double roundness = 0;
  cv::Point2d centroid;      // pixels of the image it was found in
  double disparity = -1;     // pixels, of the rectified pair; < 0: no match in the other eye
  double depth = 0;          // m, along the left camera's optical axis
  cv::Vec3d world{0, 0, 0};  // centre, world frame, m (valid when disparity > 0)
  ClosureCheck closure;
  bool cut = false;  // against the image border (kept only when asked: the other eye's blobs)
  std::vector<cv::Point> outline;
};

// edges empty: no closure test, and blobs cut by the border kept with `cut` set (the other eye's
// blobs, only matched against); hue empty: mean_hue 0.
std::vector<FoundObject> find_objects(const cv::Mat1s& labels, const cv::Mat1f& hue,
                                      const cv::Mat1b& edges, size_t colour_count,
                                      const ObjectSettings& settings,
                                      const EdgeSettings& edge_settings);

}  // namespace vision
