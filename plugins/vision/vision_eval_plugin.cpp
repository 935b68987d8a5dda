// vision_eval: measures the vision plugin against the simulator's truth over many random scenes.
// Scene after scene it lays 1..max_objects objects of its pool on the table (place_body; the
// others stay parked out of view), waits for fresh images, and scores the first /vision/objects
// message against the truth (count, 3-D centre in the robot's root frame, colour class, sphere or
// cube from roundness). Every `gaze_every`-th scene it then asks vision to attend one named object
// of the scene and times how long the gaze takes to bring its true centre within `centred_px` of
// both image centres for good, then sends the gaze home. Reports under metrics.<instance>; writes
// vision_eval.png (the last scene) and vision_eval_scenes.csv into the output folder.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "colour_classes.hpp"
#include "eval_scoring.hpp"
#include "pose_math.hpp"
#include "scene_layout.hpp"

namespace {

using cubsim::Image;
using cubsim::Vector;

struct PoolEntry {
  std::string name;
  int32_t body = -1;
  std::string colour;
  vision::PoolObject geometry;
  std::array<double, 7> parking{};
};

std::string json_list(const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(6);
  out << "[";
  for (size_t i = 0; i < values.size(); ++i) {
    out << (i ? "," : "");
    if (std::isfinite(values[i]))
      out << values[i];
    else
      out << "null";  // a gaze that never settled
  }
  out << "]";
  return out.str();
}

vision::EyeView eye_of(const Image& image) {
  vision::EyeView eye;
  eye.fx = image.fx, eye.fy = image.fy, eye.cx = image.cx, eye.cy = image.cy;
  eye.width = static_cast<int>(image.width), eye.height = static_cast<int>(image.height);
  eye.camera_to_world = vision::from_pose(image.pose);
  return eye;
}

vision::PoolObject geometry_of(const cubsim_body& body, const std::string& name) {
  if (body.geom_count != 1)
    throw std::runtime_error("vision_eval: object '" + name + "' must have exactly one shape");
  const cubsim_geom& g = body.geoms[0];
  vision::PoolObject p;
  p.shape = g.shape;
  if (g.shape == CUBSIM_SHAPE_BOX) {
    p.half_height = g.dims[2] / 2;
    p.footprint_radius = std::hypot(g.dims[0], g.dims[1]) / 2;
    p.bounding_radius =
        std::sqrt(g.dims[0] * g.dims[0] + g.dims[1] * g.dims[1] + g.dims[2] * g.dims[2]) / 2;
  } else if (g.shape == CUBSIM_SHAPE_SPHERE) {
    p.half_height = p.footprint_radius = p.bounding_radius = g.dims[0];
  } else if (g.shape == CUBSIM_SHAPE_CYLINDER) {
    p.half_height = g.dims[1] / 2;
    p.footprint_radius = g.dims[0];
    p.bounding_radius = std::hypot(g.dims[0], g.dims[1] / 2);
  } else {
    throw std::runtime_error("vision_eval: object '" + name +
                             "' must be a box, a sphere or a cylinder");
  }
  return p;
}

class VisionEval : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    scenes_ = param<int>("scenes", 300);
    max_objects_ = param<int>("max_objects", 5);
    start_ = param<double>("start", 2.5);
    settle_ = param<double>("settle", 0.12);
    gaze_every_ = param<int>("gaze_every", 10);
    gaze_time_ = param<double>("gaze_time", 2.0);
    home_time_ = param<double>("home_time", 1.5);
    centred_px_ = param<double>("centred_px", 4.0);
    score_.gate_px = param<double>("gate_px", score_.gate_px);
    score_.round_threshold = param<double>("round_threshold", score_.round_threshold);
    colour_names_ = param<std::vector<std::string>>("colours", {"red", "yellow", "green", "blue"});
    const auto area = param<std::vector<double>>("area", {0.17, 0.74, -0.49, 0.49});
    fixed_frames_ = param<int>("fixed_frames", 20);
    if (scenes_ < 0 || fixed_frames_ < 1 || max_objects_ < 1 || settle_ <= 0 || gaze_every_ < 0 ||
        area.size() != 4 || area[0] >= area[1] || area[2] >= area[3])
      throw std::runtime_error(
          "vision_eval: needs scenes >= 0 (0: the world's own scene as it stands), "
          "fixed_frames >= 1, max_objects >= 1, settle > 0, gaze_every >= 0 and "
          "area = x_low x_high y_low y_high (m) with low < high");
    area_.x_low = area[0], area_.x_high = area[1], area_.y_low = area[2], area_.y_high = area[3];
    read_table(param<std::string>("table", "table"));
    read_root();
    read_truth_colours();
    read_pool(required_param<std::vector<std::string>>("objects"));
    if (scenes_ == 0) {  // the world's own layout: every object in view where it stands
      for (size_t i = 0; i < pool_.size(); ++i) in_scene_.push_back(i);
      phase_ = Phase::Fixed;
    }
    left_ = input<Image>("/" + robot_ + "/cam/left");
    right_ = input<Image>("/" + robot_ + "/cam/right");
    objects_ = input<Vector>("/vision/objects");
    masks_ = input<Image>("/vision/debug/masks");
    attend_ = output<cubsim::Text>("/vision/attend");
    progress_ = isatty(STDERR_FILENO) != 0;
  }

  void step(double t, double) override {
    const auto left = left_.latest();
    const auto right = right_.latest();
    auto seen = objects_.take_new();
    if (!left || !right || t < start_) return;
    switch (phase_) {
      case Phase::Place:
        place_scene(left->payload, right->payload, t);
        break;
      case Phase::Settle:
        if (seen && t >= phase_start_ + settle_) score_scene(seen->payload, left->payload, t);
        break;
      case Phase::Gaze:
        follow_gaze(t, left->payload, right->payload);
        break;
      case Phase::Home:
        if (t >= phase_start_ + home_time_) next_scene();
        break;
      case Phase::Fixed:
        if (seen) score_fixed(seen->payload, left->payload);
        break;
      case Phase::Done:
        break;
    }
  }

  void stop() override {
    if (progress_) std::fputc('\n', stderr);
    const auto ratio = [](long long a, long long b) {
      return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
    };
    host().report("scenes", static_cast<double>(tally_.scenes));
    host().report("count_accuracy", ratio(tally_.count_correct, tally_.scenes));
    host().report("position_error_median_m", vision::quantile(tally_.position_errors, 0.5));
    host().report("position_error_p95_m", vision::quantile(tally_.position_errors, 0.95));
    host().report("roundness_accuracy", ratio(tally_.round_correct, tally_.round_total));
    host().report("colour_accuracy", ratio(tally_.colour_correct, tally_.matched));
    host().report("gaze_settle_s", vision::quantile(gaze_settle_, 0.5));
    host().report("gaze_trials", static_cast<double>(gaze_settle_.size()));
    host().report("gaze_settled_fraction", settled_fraction());
    host().report("objects_placed", static_cast<double>(placed_total_));
    host().report("matched", static_cast<double>(tally_.matched));
    host().report("missed", static_cast<double>(tally_.missed));
    host().report("spurious", static_cast<double>(tally_.spurious));
    host().report("round_threshold", score_.round_threshold);
    host().report("table_top_m", area_.table_top);
    report_range("sphere_roundness", tally_.sphere_roundness);
    report_range("cube_roundness", tally_.cube_roundness);
    report_range("can_roundness", tally_.can_roundness);
    host().report_json("gaze_settle_times_s", json_list(gaze_settle_));
    host().report_json("gaze_final_errors_px", json_list(gaze_final_error_));
    if (scenes_ == 0) report_fixed();
    write_csv();
    draw_picture();
  }

 private:
  enum class Phase { Place, Settle, Gaze, Home, Fixed, Done };

  void read_table(const std::string& name) {
    const int32_t table = host().find_body(name);
    if (table < 0)
      throw std::runtime_error("vision_eval: no table '" + name + "' (parameter table)");
    const cubsim_body& b = host().scene().bodies[table];
    if (b.geom_count < 1 || b.geoms[0].shape != CUBSIM_SHAPE_BOX)
      throw std::runtime_error("vision_eval: the table '" + name + "' must be a box");
    area_.table_top = b.pose[2] + b.geoms[0].pose[2] + b.geoms[0].dims[2] / 2;
  }

  void read_root() {
    const int32_t root = host().find_body(robot_ + "/root_link");
    if (root < 0) throw std::runtime_error("vision_eval: robot '" + robot_ + "' has no root_link");
    std::array<double, 7> root_pose{};
    std::copy_n(host().scene().bodies[root].pose, 7, root_pose.begin());
    world_to_root_ = vision::from_pose(root_pose).inverse();
  }

  // The classes that name each object's true colour: the built-in ones, or those of `colours`
  // with their colour_<name> ranges (as the vision plugin reads them).
  void read_truth_colours() {
    truth_classes_ = vision::default_colour_classes();
    if (!host().has_param("colour_ranges")) return;
    const auto names = required_param<std::vector<std::string>>("colour_ranges");
    truth_classes_.clear();
    for (const std::string& name : names)
      truth_classes_.push_back(vision::parse_colour_class(
          name, required_param<std::vector<double>>(("colour_" + name).c_str())));
  }

  void read_pool(const std::vector<std::string>& names) {
    const auto& classes = truth_classes_;
    for (const std::string& name : names) {
      PoolEntry e;
      e.name = name;
      e.body = host().find_body(name);
      if (e.body < 0)
        throw std::runtime_error("vision_eval: no object '" + name + "' in the world");
      const cubsim_body& b = host().scene().bodies[e.body];
      if (scenes_ > 0)
        e.geometry = geometry_of(b, name);
      else if (b.geom_count == 1)
        e.geometry.shape = b.geoms[0].shape;  // compound objects count as neither ball nor cube
      std::copy_n(b.pose, 7, e.parking.begin());
      // The true colour class: the object's own RGB through the built-in HSV classes.
      const cv::Mat3b swatch(1, 1,
                             cv::Vec3b(cv::saturate_cast<uint8_t>(255 * b.geoms[0].rgba[0]),
                                       cv::saturate_cast<uint8_t>(255 * b.geoms[0].rgba[1]),
                                       cv::saturate_cast<uint8_t>(255 * b.geoms[0].rgba[2])));
      const int k = vision::classify_pixels(swatch, classes)(0, 0);
      e.colour = k >= 0 ? classes[static_cast<size_t>(k)].name : "none";
      pool_.push_back(e);
    }
    if (pool_.empty()) throw std::runtime_error("vision_eval: parameter 'objects' names none");
  }

  void place_scene(const Image& left, const Image& right, double t) {
    for (size_t i : in_scene_) host().place_body(pool_[i].body, pool_[i].parking);
    in_scene_.clear();
    std::vector<vision::PoolObject> geometry;
    for (const PoolEntry& e : pool_) geometry.push_back(e.geometry);
    const int wanted = 1 + static_cast<int>(host().random_uniform() * max_objects_);
    const auto layout = vision::random_layout(
        geometry, static_cast<size_t>(std::min(wanted, max_objects_)), area_,
        {eye_of(left), eye_of(right)}, [this] { return host().random_uniform(); });
    for (const vision::Placement& p : layout) {
      host().place_body(pool_[p.object].body, p.pose);
      in_scene_.push_back(p.object);
    }
    placed_total_ += static_cast<long long>(layout.size());
    phase_ = Phase::Settle;
    phase_start_ = t;
  }

  std::vector<vision::TruthInView> truth_in_view(const Image& left) {
    const vision::EyeView eye = eye_of(left);
    std::vector<vision::TruthInView> truth;
    for (size_t i : in_scene_) {
      const PoolEntry& e = pool_[i];
      const cubsim::Pose p = host().body_pose(e.body);
      const cv::Vec3d world(p[0], p[1], p[2]);
      vision::TruthInView t;
      t.name = e.name, t.shape = e.geometry.shape, t.colour = e.colour;
      t.root = world_to_root_.apply(world);
      t.left_pixel = vision::project_disc(eye, world, 0).centre;
      truth.push_back(t);
    }
    return truth;
  }

  void score_scene(const Vector& seen, const Image& left, double t) {
    const auto truth = truth_in_view(left);
    const auto entries = vision::parse_objects(seen.values, static_cast<int>(left.width),
                                               static_cast<int>(left.height));
    const long long matched_before = tally_.matched;
    vision::score_frame(truth, entries, colour_names_, score_, tally_);
    rows_.push_back({static_cast<double>(truth.size()), static_cast<double>(entries.size()),
                     static_cast<double>(tally_.matched - matched_before)});
    last_left_ = left;
    if (entries.size() != truth.size() && failures_drawn_ < kFailuresDrawn)
      draw_picture("vision_eval_miscount_" + std::to_string(++failures_drawn_) + ".png");
    const long long scene = tally_.scenes;
    if (progress_)
      std::fprintf(stderr, "\rvision_eval: scene %lld/%d", scene, scenes_), std::fflush(stderr);
    if (gaze_every_ > 0 && scene % gaze_every_ == 0 && !in_scene_.empty()) {
      start_gaze(left, t);
    } else {
      next_scene();
      phase_start_ = t;
    }
  }

  // One frame of the world's own scene: which objects are seen with their colour, and whether
  // of each colour's ball and cube the ball is the rounder.
  void score_fixed(const Vector& seen, const Image& left) {
    const auto truth = truth_in_view(left);
    const auto entries = vision::parse_objects(seen.values, static_cast<int>(left.width),
                                               static_cast<int>(left.height));
    vision::score_frame(truth, entries, colour_names_, score_, tally_);
    std::map<std::string, std::pair<double, double>> ball_cube;  // colour -> roundness of each
    for (const auto& t : truth) {
      const vision::SeenEntry* nearest = nullptr;
      double best = score_.gate_px;
      for (const auto& s : entries)
        if (cv::norm(s.left_pixel - t.left_pixel) <= best)
          best = cv::norm(s.left_pixel - t.left_pixel), nearest = &s;
      FixedRecord& r = fixed_[t.name];
      ++r.frames;
      if (!nearest) continue;
      ++r.seen;
      r.roundness.push_back(nearest->roundness);
      r.position_error.push_back(cv::norm(nearest->root - t.root));
      const bool right_colour = nearest->colour >= 0 &&
                                static_cast<size_t>(nearest->colour) < colour_names_.size() &&
                                colour_names_[static_cast<size_t>(nearest->colour)] == t.colour;
      r.right_colour += right_colour;
      if (t.shape == CUBSIM_SHAPE_SPHERE) ball_cube[t.colour].first = nearest->roundness;
      if (t.shape == CUBSIM_SHAPE_BOX) ball_cube[t.colour].second = nearest->roundness;
    }
    bool rule = true;
    for (const auto& [colour, pair] : ball_cube)
      if (pair.first > 0 && pair.second > 0 && !(pair.first > pair.second)) rule = false;
    rule_frames_ += rule;
    last_left_ = left;
    if (tally_.scenes >= fixed_frames_) {
      phase_ = Phase::Done;
      host().request_stop(false, "vision_eval: the scene measured");
    }
  }

  void report_fixed() {
    std::ostringstream out;
    out << "{";
    bool first = true;
    for (const auto& [name, r] : fixed_) {
      out << (first ? "" : ",") << "\"" << name
          << "\":{\"seen\":" << (r.frames ? static_cast<double>(r.seen) / r.frames : 0.0)
          << ",\"right_colour\":" << (r.seen ? static_cast<double>(r.right_colour) / r.seen : 0.0)
          << ",\"roundness\":" << (r.roundness.empty() ? 0.0 : vision::quantile(r.roundness, 0.5))
          << ",\"position_error_m\":"
          << (r.position_error.empty() ? 0.0 : vision::quantile(r.position_error, 0.5)) << "}";
      first = false;
    }
    out << "}";
    host().report_json("objects", out.str());
    host().report("ball_rounder_than_cube",
                  tally_.scenes ? static_cast<double>(rule_frames_) / tally_.scenes : 0.0);
  }

  void start_gaze(const Image& left, double t) {
    const PoolEntry& target = pool_[in_scene_.front()];
    gaze_target_ = in_scene_.front();
    const cubsim::Pose p = host().body_pose(target.body);
    const cv::Point2d pixel = vision::project_disc(eye_of(left), {p[0], p[1], p[2]}, 0).centre;
    std::ostringstream ask;
    ask << target.colour << " " << pixel.x / left.width << " " << pixel.y / left.height;
    attend_.publish(cubsim::Text{ask.str()});
    phase_ = Phase::Gaze;
    phase_start_ = t;
    settled_at_ = -1;
  }

  void follow_gaze(double t, const Image& left, const Image& right) {
    const cubsim::Pose p = host().body_pose(pool_[gaze_target_].body);
    const cv::Vec3d world(p[0], p[1], p[2]);
    const auto off_centre = [&](const Image& image) {
      return cv::norm(vision::project_disc(eye_of(image), world, 0).centre -
                      cv::Point2d(image.cx, image.cy));
    };
    const double error = std::max(off_centre(left), off_centre(right));
    if (error <= centred_px_) {
      if (settled_at_ < 0) settled_at_ = t;
    } else {
      settled_at_ = -1;  // settled means: stays centred from then on
    }
    if (t < phase_start_ + gaze_time_) return;
    gaze_settle_.push_back(settled_at_ >= 0 ? settled_at_ - phase_start_
                                            : std::numeric_limits<double>::infinity());
    gaze_final_error_.push_back(error);
    attend_.publish(cubsim::Text{"none"});
    phase_ = Phase::Home;
    phase_start_ = t;
  }

  void next_scene() {
    if (tally_.scenes >= scenes_) {
      phase_ = Phase::Done;
      host().request_stop(false, "vision_eval: all scenes measured");
      return;
    }
    phase_ = Phase::Place;
  }

  double settled_fraction() const {
    if (gaze_settle_.empty()) return 0;
    const auto settled = std::count_if(gaze_settle_.begin(), gaze_settle_.end(),
                                       [](double s) { return std::isfinite(s); });
    return static_cast<double>(settled) / static_cast<double>(gaze_settle_.size());
  }

  void report_range(const std::string& key, const std::vector<double>& values) {
    std::ostringstream out;
    out << "{\"count\":" << values.size();
    if (!values.empty())
      out << ",\"min\":" << vision::quantile(values, 0)
          << ",\"p05\":" << vision::quantile(values, 0.05)
          << ",\"median\":" << vision::quantile(values, 0.5)
          << ",\"p95\":" << vision::quantile(values, 0.95)
          << ",\"max\":" << vision::quantile(values, 1);
    out << "}";
    host().report_json(key, out.str());
  }

  void write_csv() {
    std::ofstream csv(std::filesystem::path(host().output_dir()) / "vision_eval_scenes.csv");
    csv << "scene,objects,seen,matched\n";
    for (size_t i = 0; i < rows_.size(); ++i)
      csv << i + 1 << "," << rows_[i][0] << "," << rows_[i][1] << "," << rows_[i][2] << "\n";
  }

  void draw_picture(const std::string& file_name = "vision_eval.png") {
    auto masks = masks_.latest();
    if (last_left_.pixels.empty()) return;
    cv::Mat3b left(static_cast<int>(last_left_.height), static_cast<int>(last_left_.width),
                   reinterpret_cast<cv::Vec3b*>(last_left_.pixels.data()));
    cv::Mat3b picture = left.clone();
    if (masks && masks->payload.width == last_left_.width &&
        masks->payload.height == last_left_.height) {
      const cv::Mat3b m(static_cast<int>(masks->payload.height),
                        static_cast<int>(masks->payload.width),
                        reinterpret_cast<cv::Vec3b*>(masks->payload.pixels.data()));
      cv::hconcat(left, m, picture);
    }
    for (const auto& t : truth_in_view(last_left_))
      cv::drawMarker(picture, t.left_pixel, cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 10, 1);
    cv::Mat3b bgr;
    cv::cvtColor(picture, bgr, cv::COLOR_RGB2BGR);
    cv::resize(bgr, bgr, {}, 2, 2, cv::INTER_NEAREST);
    cv::imwrite((std::filesystem::path(host().output_dir()) / file_name).string(), bgr);
  }

  struct FixedRecord {
    long long frames = 0, seen = 0, right_colour = 0;
    std::vector<double> roundness, position_error;
  };
  std::vector<vision::ColourClass> truth_classes_;
  std::map<std::string, FixedRecord> fixed_;
  long long rule_frames_ = 0;
  int fixed_frames_ = 20;
  std::string robot_;
  int scenes_ = 300, max_objects_ = 5, gaze_every_ = 10;
  double start_ = 2.5, settle_ = 0.12, gaze_time_ = 2, home_time_ = 1.5, centred_px_ = 4;
  vision::ScoreSettings score_;
  vision::LayoutArea area_;
  std::vector<std::string> colour_names_;
  vision::RigidTransform world_to_root_;
  std::vector<PoolEntry> pool_;
  std::vector<size_t> in_scene_;
  size_t gaze_target_ = 0;
  cubsim::Input<Image> left_, right_, masks_;
  cubsim::Input<Vector> objects_;
  cubsim::Output<cubsim::Text> attend_;
  Phase phase_ = Phase::Place;
  double phase_start_ = 0, settled_at_ = -1;
  vision::EvalTally tally_;
  long long placed_total_ = 0;
  std::vector<double> gaze_settle_, gaze_final_error_;
  std::vector<std::array<double, 3>> rows_;
  Image last_left_;
  bool progress_ = false;
  static constexpr int kFailuresDrawn = 5;  // the first scenes seen wrong, drawn for a look
  int failures_drawn_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(VisionEval, "vision_eval", "2.0.0", CUBSIM_KIND_EXPERIMENT,
              "measures the vision plugin against the simulator's truth over random scenes")
