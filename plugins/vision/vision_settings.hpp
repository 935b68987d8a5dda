// The vision plugin's parameters read from the world file (see README.md for the list).
#pragma once

#include <cubsim/host.hpp>
#include <string>
#include <vector>

#include "gaze_controller.hpp"
#include "vision_pipeline.hpp"

namespace vision {

struct TemplateSettings {
  std::string file;  // empty: no template tracking
  std::vector<double> scales{1.0}, angles{0.0};
  double min_score = 0.7;
};

struct VisionSettings {
  std::string robot = "icub";
  std::string root_body = "icub/root_link";
  PipelineSettings pipeline;
  GazeSettings gaze;
  bool gaze_enabled = true;
  std::string attend_colour;  // empty: the largest object
  double max_depth = 1.5;     // m: depth feature 1 at this distance
  int max_objects = 10;       // objects feature 1 at this count
  double baseline = 0.068;    // m, for depth from vergence
  TemplateSettings templates;
  // A stereo pair identical to the last one (a still head looking at a still scene) is not
  // processed again: the last frame's objects are published anew.
  bool reuse_unchanged = false;
};

VisionSettings read_settings(const cubsim::Host& host);

}  // namespace vision
