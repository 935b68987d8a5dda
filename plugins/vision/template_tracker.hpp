// Template tracking by normalised cross-correlation (OpenCV's TM_CCOEFF_NORMED). A tracker holds
// one template or a set made from one picture at several scales and rotations (the robot's own
// hand looks different as the arm moves); the best match over the set wins.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace vision {

struct TemplateMatch {
  bool found = false;
  cv::Point2d centre;           // pixels
  double score = -1;            // normalised correlation, -1..1
  double scale = 1, angle = 0;  // of the winning template, angle in degrees
};

class TemplateTracker {
 public:
  // A single template.
  explicit TemplateTracker(const cv::Mat1b& picture);
  // The picture at every scale x angle; rotated copies keep the whole picture (corners padded
  // with its mean grey).
  TemplateTracker(const cv::Mat1b& picture, const std::vector<double>& scales,
                  const std::vector<double>& angles_degrees);

  TemplateMatch match(const cv::Mat1b& image, double min_score) const;
  size_t size() const { return set_.size(); }

 private:
  struct Entry {
    cv::Mat1b picture;
    double scale, angle;
  };
  std::vector<Entry> set_;
};

}  // namespace vision
