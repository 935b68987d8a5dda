#include "vision_settings.hpp"

#include <stdexcept>

namespace vision {

namespace {
template <size_t N>
void read_array(const cubsim::Host& host, const char* name, std::array<double, N>& out) {
  if (!host.has_param(name)) return;
  const auto values = host.param<std::vector<double>>(name, {});
  if (values.size() != N)
    throw std::runtime_error(std::string("parameter '") + name + "' needs " + std::to_string(N) +
                             " numbers (neck pitch, roll, yaw, eyes tilt, version, vergence)");
  std::copy(values.begin(), values.end(), out.begin());
}
}  // namespace

VisionSettings read_settings(const cubsim::Host& host) {
  VisionSettings s;
  s.robot = host.param<std::string>("robot", s.robot);
  s.root_body = host.param<std::string>("root_body", s.robot + "/root_link");

  PipelineSettings& p = s.pipeline;
  if (host.has_param("colours")) {
    p.colours.clear();
    for (const std::string& name : host.param<std::vector<std::string>>("colours", {})) {
      const std::string key = "colour_" + name;
      const auto ranges = host.required_param<std::vector<double>>(key.c_str());
      p.colours.push_back(parse_colour_class(name, ranges));
    }
    if (p.colours.empty()) throw std::runtime_error("parameter 'colours' names no colour");
  }
  p.disparity.max_disparity = host.param<int>("max_disparity", p.disparity.max_disparity);
  p.disparity.block_size = host.param<int>("block_size", p.disparity.block_size);
  p.disparity.discontinuity_jump =
      host.param<double>("discontinuity_jump", p.disparity.discontinuity_jump);
  p.edges.canny_low = host.param<double>("canny_low", p.edges.canny_low);
  p.edges.canny_high = host.param<double>("canny_high", p.edges.canny_high);
  p.edges.closing_window = host.param<int>("closing_window", p.edges.closing_window);
  p.objects.min_area = host.param<double>("min_area", p.objects.min_area);
  p.objects.max_area = host.param<double>("max_area", p.objects.max_area);
  p.dense_disparity = host.param<bool>("dense_disparity", p.dense_disparity);
  p.matching.max_ray_gap = host.param<double>("max_ray_gap", p.matching.max_ray_gap);
  if (p.matching.max_ray_gap <= 0)
    throw std::runtime_error("parameter 'max_ray_gap' must be > 0 (m; 0.01 is the default)");

  s.gaze_enabled = host.param<bool>("gaze", s.gaze_enabled);
  s.gaze.eye_gain = host.param<double>("eye_gain", s.gaze.eye_gain);
  s.gaze.neck_gain = host.param<double>("neck_gain", s.gaze.neck_gain);
  read_array(host, "gaze_home", s.gaze.home);
  s.attend_colour = host.param<std::string>("attend", s.attend_colour);
  s.max_depth = host.param<double>("max_depth", s.max_depth);
  s.max_objects = host.param<int>("max_objects", s.max_objects);
  s.baseline = host.param<double>("baseline", s.baseline);

  s.reuse_unchanged = host.param<bool>("reuse_unchanged", s.reuse_unchanged);
  s.templates.file = host.param<std::string>("template_file", "");
  s.templates.scales = host.param<std::vector<double>>("template_scales", s.templates.scales);
  s.templates.angles = host.param<std::vector<double>>("template_angles", s.templates.angles);
  s.templates.min_score = host.param<double>("template_min_score", s.templates.min_score);
  return s;
}

}  // namespace vision
