// Milliseconds per stereo frame of the vision pipeline (plugins/vision), per stage, on one core:
// a 320x240 stereo pair of the eyes' view of the table with five objects (drawn from the same
// pinhole cameras the simulator's eyes have, 68 mm apart and verged on the table), processed
// again and again; the median CPU time of each stage over the frames (the pipeline's own thread
// CPU clock, so other jobs on the machine do not count), with dense disparity and without.
// With --images DIR (a folder written by `cubsim run WORLD --record DIR`), the recorded eye
// images instead, every pair once per repeat, without dense disparity (the enactive worlds'
// setting; the cameras' poses are the synthetic ones, which only move the triangulated centres).
//   bench_vision [--frames N] [--images DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "vision_pipeline.hpp"

namespace {

vision::PinholeCamera eye(double y, double yaw) {
  vision::PinholeCamera c;
  c.fx = c.fy = 257.34, c.cx = 160, c.cy = 120, c.size = {320, 240};
  // Looking along world +x, 45 degrees down, turned by yaw: optical x right, y down, z forward.
  const double down = 0.785;
  const cv::Matx33d look(0, -std::sin(down), std::cos(down), -1, 0, 0, 0, -std::cos(down),
                         -std::sin(down));
  const cv::Matx33d turn(std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0,
                         1);
  c.camera_to_world.rotation = turn * look;
  c.camera_to_world.translation = {0.11, y, 0.92};
  return c;
}

cv::Point project(const vision::PinholeCamera& c, const cv::Vec3d& world) {
  const cv::Vec3d p = c.camera_to_world.inverse().apply(world);
  return {static_cast<int>(c.fx * p[0] / p[2] + c.cx), static_cast<int>(c.fy * p[1] / p[2] + c.cy)};
}

struct Ball {
  cv::Vec3d centre;
  double radius;
  cv::Scalar colour;
};

cv::Mat3b draw(const vision::PinholeCamera& c, const std::vector<Ball>& balls) {
  cv::Mat3b image(c.size, cv::Vec3b(134, 89, 45));
  cv::RNG noise(7);
  for (int y = 0; y < image.rows; ++y)  // a faint texture, as the table's shading gives
    for (int x = 0; x < image.cols; ++x)
      image(y, x)[0] += static_cast<uint8_t>(noise.uniform(0, 4));
  for (const Ball& b : balls) {
    const cv::Point centre = project(c, b.centre);
    const cv::Vec3d p = c.camera_to_world.inverse().apply(b.centre);
    const int r = static_cast<int>(c.fx * b.radius / p[2]);
    for (int k = r; k > 0; --k)  // shaded: darker towards the rim
      cv::circle(image, centre, k, b.colour * (0.55 + 0.45 * (1.0 - double(k) / r)), cv::FILLED);
  }
  return image;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

void measure(const char* name, bool dense, int max_disparity, bool three_way, int frames,
             const cv::Mat3b& left, const cv::Mat3b& right, const vision::PinholeCamera& lc,
             const vision::PinholeCamera& rc) {
  vision::PipelineSettings settings;
  settings.dense_disparity = dense;
  settings.disparity.max_disparity = max_disparity;
  settings.disparity.three_way = three_way;
  vision::VisionPipeline pipeline(settings);
  std::map<std::string, std::vector<double>> stages;
  std::vector<double> totals;
  size_t objects = 0;
  for (int i = 0; i < frames + 3; ++i) {
    const vision::StereoFrame frame = pipeline.process(left, right, lc, rc);
    if (i < 3) continue;  // warm-up
    double total = 0;
    for (const auto& [stage, ms] : frame.stage_ms) stages[stage].push_back(ms), total += ms;
    totals.push_back(total);
    objects = frame.objects.size();
  }
  std::printf("%s (%zu objects found):", name, objects);
  for (const auto& [stage, ms] : stages) std::printf(" %s %.2f", stage.c_str(), median(ms));
  const double total = median(totals);
  std::printf(" | total %.2f ms = %.0f stereo frames/s\n", total, 1000.0 / total);
}

// The recorded pairs of a --record folder: DIR/icub_cam_left/000001.png with
// DIR/icub_cam_right/000001.png, and so on, as RGB.
std::vector<std::pair<cv::Mat3b, cv::Mat3b>> recorded_pairs(const std::filesystem::path& dir) {
  std::vector<std::pair<cv::Mat3b, cv::Mat3b>> pairs;
  const auto read_rgb = [](const std::filesystem::path& file) {
    cv::Mat3b rgb;
    if (!std::filesystem::exists(file)) return rgb;
    const cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return rgb;
  };
  for (int i = 1;; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    const cv::Mat3b left = read_rgb(dir / "icub_cam_left" / name);
    const cv::Mat3b right = read_rgb(dir / "icub_cam_right" / name);
    if (left.empty() || right.empty()) break;
    pairs.emplace_back(left, right);
  }
  return pairs;
}

void measure_recorded(const std::filesystem::path& dir, int repeats,
                      const vision::PinholeCamera& lc, const vision::PinholeCamera& rc) {
  const auto pairs = recorded_pairs(dir);
  if (pairs.empty()) {
    std::fprintf(stderr,
                 "bench_vision: no recorded pairs in %s (expected icub_cam_left/000001.png and "
                 "icub_cam_right/000001.png, as cubsim run --record writes)\n",
                 dir.string().c_str());
    std::exit(2);
  }
  vision::PipelineSettings settings;
  settings.dense_disparity = false;
  vision::VisionPipeline pipeline(settings);
  std::map<std::string, std::vector<double>> stages;
  std::vector<double> totals;
  for (int r = 0; r < repeats; ++r)
    for (const auto& [left, right] : pairs) {
      const vision::StereoFrame frame = pipeline.process(left, right, lc, rc);
      double total = 0;
      for (const auto& [stage, ms] : frame.stage_ms) stages[stage].push_back(ms), total += ms;
      totals.push_back(total);
    }
  std::printf("%zu recorded pairs x %d, no dense disparity:", pairs.size(), repeats);
  for (const auto& [stage, ms] : stages) std::printf(" %s %.3f", stage.c_str(), median(ms));
  std::printf(" | total %.3f ms\n", median(totals));
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 100;
  std::string images;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--frames") frames = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--images") images = argv[i + 1];
  }
  cv::setNumThreads(1);  // one core
  const double verge = std::atan2(0.034, 0.5);
  const auto left_camera = eye(0.034, -verge), right_camera = eye(-0.034, verge);
  if (!images.empty()) {
    measure_recorded(images, std::max(1, frames / 20), left_camera, right_camera);
    return 0;
  }
  const std::vector<Ball> balls{{{0.35, 0.08, 0.58}, 0.03, {230, 30, 30}},
                                {{0.42, -0.05, 0.57}, 0.025, {25, 205, 50}},
                                {{0.30, -0.10, 0.58}, 0.03, {25, 50, 230}},
                                {{0.48, 0.12, 0.575}, 0.025, {230, 215, 25}},
                                {{0.28, 0.02, 0.565}, 0.015, {25, 205, 50}}};
  const cv::Mat3b left = draw(left_camera, balls), right = draw(right_camera, balls);
  measure("SGBM 5 directions, 96 levels", true, 96, false, frames, left, right, left_camera,
          right_camera);
  measure("SGBM 3 directions, 96 levels", true, 96, true, frames, left, right, left_camera,
          right_camera);
  measure("SGBM 3 directions, 64 levels", true, 64, true, frames, left, right, left_camera,
          right_camera);
  measure("no dense disparity", false, 64, true, frames, left, right, left_camera, right_camera);
  return 0;
}
