// Scores one frame of /vision/objects against the true scene: each true object is matched to the
// seen object nearest its projected centre in the left image (within a gate); the tallies give
// the vision evaluation's accuracies and position errors.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vision {

struct TruthInView {
  std::string name;
  int shape = 0;           // CUBSIM_SHAPE_*
  std::string colour;      // class name
  cv::Vec3d root;          // centre in the robot's root frame, m
  cv::Point2d left_pixel;  // projected centre in the left image
};

struct SeenEntry {
  cv::Point2d left_pixel;  // centre in the left image
  cv::Vec3d root;
  int colour = -1;
  double roundness = 0;
};

// Parses /vision/objects: count, then ten fields per object (see plugins/vision/README.md).
std::vector<SeenEntry> parse_objects(const std::vector<double>& values, int width, int height);

struct EvalTally {
  long long scenes = 0, count_correct = 0;
  long long matched = 0, colour_correct = 0, round_total = 0, round_correct = 0;
  long long missed = 0, spurious = 0;
  std::vector<double> position_errors;  // m
  std::vector<double> sphere_roundness, cube_roundness, can_roundness;
};

struct ScoreSettings {
  double gate_px = 15;            // a seen object farther than this from every truth is spurious
  double round_threshold = 0.93;  // roundness at or above: a sphere
};

void score_frame(const std::vector<TruthInView>& truth, const std::vector<SeenEntry>& seen,
                 const std::vector<std::string>& colour_names, const ScoreSettings& settings,
                 EvalTally& tally);

// Linear interpolation between order statistics; NaN for no values.
double quantile(std::vector<double> values, double q);

}  // namespace vision
