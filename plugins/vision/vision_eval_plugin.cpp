// vision_eval: measures the vision plugin against the simulator's truth. From sim time `settle`
// it compares every /vision/objects message with the true objects in view of both eyes (count,
// 3-D centre in the robot's root frame, colour class, sphere-or-cube from roundness); at
// `gaze_start` it asks vision to attend the colour of `gaze_target` and measures how long the
// gaze takes to bring that object's true centre within `centred_px` of both image centres for
// good. It reports under metrics.<instance> and draws vision_eval.png in the output folder.
#include <algorithm>
#include <cmath>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "colour_classes.hpp"
#include "pose_math.hpp"

namespace {

using cubsim::Image;
using cubsim::Vector;

struct TrueObject {
  std::string name;
  int32_t body = -1;
  int shape = 0;
  std::string colour;
  cv::Vec3d root;  // centre in the robot's root frame
  cv::Vec3d world;
};

struct Projection {
  bool inside = false;
  cv::Point2d pixel;
};

Projection project(const Image& image, const cv::Vec3d& world, double margin) {
  const cv::Vec3d c = vision::from_pose(image.pose).inverse().apply(world);
  Projection p;
  if (c[2] <= 0) return p;
  p.pixel = {image.fx * c[0] / c[2] + image.cx, image.fy * c[1] / c[2] + image.cy};
  p.inside = p.pixel.x >= margin && p.pixel.y >= margin && p.pixel.x < image.width - margin &&
             p.pixel.y < image.height - margin;
  return p;
}

std::string json_list(const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(9);
  out << "[";
  for (size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
  out << "]";
  return out.str();
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const size_t i = static_cast<size_t>(at);
  const double f = at - static_cast<double>(i);
  return i + 1 < values.size() ? values[i] * (1 - f) + values[i + 1] * f : values[i];
}

class VisionEval : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    settle_ = param<double>("settle", 1.0);
    gaze_start_ = param<double>("gaze_start", 2.0);
    centred_px_ = param<double>("centred_px", 4.0);
    margin_px_ = param<double>("margin_px", 10.0);
    round_threshold_ = param<double>("round_threshold", 0.88);
    colour_names_ = param<std::vector<std::string>>("colours", {"red", "yellow", "green", "blue"});
    const auto truth_classes = vision::default_colour_classes();
    const int32_t root = host().find_body(robot_ + "/root_link");
    if (root < 0) throw std::runtime_error("vision_eval: robot '" + robot_ + "' has no root_link");
    std::array<double, 7> root_pose{};
    std::copy_n(host().scene().bodies[root].pose, 7, root_pose.begin());
    world_to_root_ = vision::from_pose(root_pose).inverse();
    for (const std::string& name : required_param<std::vector<std::string>>("objects")) {
      TrueObject t;
      t.name = name;
      t.body = host().find_body(name);
      if (t.body < 0)
        throw std::runtime_error("vision_eval: no object '" + name + "' in the world");
      const cubsim_body& b = host().scene().bodies[t.body];
      if (b.geom_count == 0)
        throw std::runtime_error("vision_eval: object '" + name + "' has no shape");
      t.shape = b.geoms[0].shape;
      // The true colour class: the object's own RGB through the built-in HSV classes.
      cv::Mat3b swatch(1, 1,
                       cv::Vec3b(cv::saturate_cast<uint8_t>(255 * b.geoms[0].rgba[0]),
                                 cv::saturate_cast<uint8_t>(255 * b.geoms[0].rgba[1]),
                                 cv::saturate_cast<uint8_t>(255 * b.geoms[0].rgba[2])));
      const int k = vision::classify_pixels(swatch, truth_classes)(0, 0);
      t.colour = k >= 0 ? truth_classes[static_cast<size_t>(k)].name : "none";
      truth_.push_back(t);
    }
    gaze_target_ = param<std::string>("gaze_target", truth_.empty() ? "" : truth_.front().name);
    left_ = input<Image>("/" + robot_ + "/cam/left");
    right_ = input<Image>("/" + robot_ + "/cam/right");
    objects_ = input<Vector>("/vision/objects");
    masks_ = input<Image>("/vision/debug/masks");
    attend_ = output<cubsim::Text>("/vision/attend");
  }

  void step(double t, double) override {
    for (TrueObject& o : truth_) {
      const cubsim::Pose p = host().body_pose(o.body);
      o.world = cv::Vec3d(p[0], p[1], p[2]);
      o.root = world_to_root_.apply(o.world);
    }
    const auto left = left_.latest();
    const auto right = right_.latest();
    if (!left || !right) return;
    if (auto seen = objects_.take_new(); seen && t >= settle_ && t < gaze_start_)
      score_objects(seen->payload, left->payload, right->payload);
    if (t >= gaze_start_) follow_gaze(t, left->payload, right->payload);
    if (t >= settle_ && t < gaze_start_) last_left_ = left->payload;
  }

  void stop() override {
    const double frames = static_cast<double>(frames_);
    host().report("frames", frames);
    host().report("objects_in_view", last_in_view_);
    host().report("count_accuracy", frames ? count_correct_ / frames : 0.0);
    host().report("position_error_median_m", quantile(errors_, 0.5));
    host().report("position_error_p95_m", quantile(errors_, 0.95));
    host().report("colour_accuracy", matched_ ? colour_correct_ / matched_ : 0.0);
    host().report("roundness_accuracy", round_total_ ? round_correct_ / round_total_ : 0.0);
    host().report("gaze_settle_s", settled_at_ >= 0 ? settled_at_ - gaze_start_ : -1.0);
    host().report("gaze_final_error_px", last_gaze_error_);
    host().report_json("position_errors_m", json_list(errors_));
    host().report_json("sphere_roundness", json_list(sphere_roundness_));
    host().report_json("cube_roundness", json_list(cube_roundness_));
    host().report("count_correct", count_correct_);
    host().report("matched", matched_);
    host().report("colour_correct", colour_correct_);
    host().report("round_total", round_total_);
    host().report("round_correct", round_correct_);
    draw_picture();
  }

 private:
  void score_objects(const Vector& seen, const Image& left, const Image& right) {
    std::vector<const TrueObject*> in_view;
    for (const TrueObject& o : truth_)
      if (project(left, o.world, margin_px_).inside && project(right, o.world, margin_px_).inside)
        in_view.push_back(&o);
    last_in_view_ = static_cast<double>(in_view.size());
    const size_t count = seen.values.empty() ? 0 : static_cast<size_t>(seen.values[0]);
    ++frames_;
    if (count == in_view.size()) ++count_correct_;
    constexpr size_t kFields = 10;
    std::vector<bool> taken(in_view.size(), false);
    last_seen_.clear();
    for (size_t i = 0; i < count && 1 + (i + 1) * kFields <= seen.values.size(); ++i) {
      const double* f = &seen.values[1 + i * kFields];
      const cv::Vec3d position(f[3], f[4], f[5]);
      last_seen_.push_back(position);
      // The nearest true object not matched yet.
      size_t best = in_view.size();
      double best_distance = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < in_view.size(); ++k) {
        const double d = cv::norm(in_view[k]->root - position);
        if (!taken[k] && d < best_distance) best = k, best_distance = d;
      }
      if (best == in_view.size()) continue;
      taken[best] = true;
      const TrueObject& truth = *in_view[best];
      errors_.push_back(best_distance);
      ++matched_;
      const int colour = static_cast<int>(f[6]);
      if (colour >= 0 && static_cast<size_t>(colour) < colour_names_.size() &&
          colour_names_[static_cast<size_t>(colour)] == truth.colour)
        ++colour_correct_;
      const double roundness = f[8];
      if (truth.shape == CUBSIM_SHAPE_SPHERE || truth.shape == CUBSIM_SHAPE_BOX) {
        const bool says_sphere = roundness >= round_threshold_;
        ++round_total_;
        if (says_sphere == (truth.shape == CUBSIM_SHAPE_SPHERE)) ++round_correct_;
        (truth.shape == CUBSIM_SHAPE_SPHERE ? sphere_roundness_ : cube_roundness_)
            .push_back(roundness);
      }
    }
  }

  void follow_gaze(double t, const Image& left, const Image& right) {
    const auto target = std::find_if(truth_.begin(), truth_.end(),
                                     [&](const TrueObject& o) { return o.name == gaze_target_; });
    if (target == truth_.end()) return;
    if (!asked_) {
      attend_.publish(cubsim::Text{target->colour});
      asked_ = true;
    }
    const Projection l = project(left, target->world, 0), r = project(right, target->world, 0);
    const double error = std::max(cv::norm(l.pixel - cv::Point2d(left.cx, left.cy)),
                                  cv::norm(r.pixel - cv::Point2d(right.cx, right.cy)));
    last_gaze_error_ = error;
    if (error <= centred_px_) {
      if (settled_at_ < 0) settled_at_ = t;
    } else {
      settled_at_ = -1;  // settled means: stays centred from then on
    }
  }

  void draw_picture() {
    auto masks = masks_.latest();
    if (last_left_.pixels.empty()) return;
    cv::Mat3b left(static_cast<int>(last_left_.height), static_cast<int>(last_left_.width),
                   reinterpret_cast<cv::Vec3b*>(last_left_.pixels.data()));
    cv::Mat3b picture;
    if (masks && masks->payload.width == last_left_.width) {
      cv::Mat3b m(static_cast<int>(masks->payload.height), static_cast<int>(masks->payload.width),
                  reinterpret_cast<cv::Vec3b*>(masks->payload.pixels.data()));
      cv::hconcat(left, m, picture);
    } else {
      picture = left.clone();
    }
    for (const TrueObject& o : truth_) {
      const Projection p = project(last_left_, o.world, 0);
      if (p.inside)
        cv::drawMarker(picture, p.pixel, cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 10, 1);
    }
    for (const cv::Vec3d& root : last_seen_) {
      const Projection p = project(last_left_, world_to_root_.inverse().apply(root), 0);
      if (p.inside) cv::circle(picture, p.pixel, 4, cv::Scalar(0, 0, 0), 1);
    }
    cv::Mat3b bgr;
    cv::cvtColor(picture, bgr, cv::COLOR_RGB2BGR);
    cv::resize(bgr, bgr, {}, 2, 2, cv::INTER_NEAREST);
    const auto file = std::filesystem::path(host().output_dir()) / "vision_eval.png";
    cv::imwrite(file.string(), bgr);
  }

  std::string robot_, gaze_target_;
  double settle_ = 1, gaze_start_ = 2, centred_px_ = 4, margin_px_ = 10, round_threshold_ = 0.88;
  std::vector<std::string> colour_names_;
  vision::RigidTransform world_to_root_;
  std::vector<TrueObject> truth_;
  cubsim::Input<Image> left_, right_, masks_;
  cubsim::Input<Vector> objects_;
  cubsim::Output<cubsim::Text> attend_;
  Image last_left_;
  std::vector<cv::Vec3d> last_seen_;
  long long frames_ = 0;
  double count_correct_ = 0, matched_ = 0, colour_correct_ = 0, round_total_ = 0,
         round_correct_ = 0;
  double last_in_view_ = 0, settled_at_ = -1, last_gaze_error_ = -1;
  std::vector<double> errors_, sphere_roundness_, cube_roundness_;
  bool asked_ = false;
};

}  // namespace

CUBSIM_PLUGIN(VisionEval, "vision_eval", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "measures the vision plugin against the simulator's truth")
