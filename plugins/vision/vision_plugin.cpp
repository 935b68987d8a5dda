// vision: reads both eye images and publishes the objects in front of the robot, the attended
// object's features and the gaze, and turns the head and eyes towards the attended object.
// It works on the images only (their pixels, intrinsics and camera poses).
#include <cmath>
#include <ctime>
#include <cubsim/plugin.hpp>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "attention_features.hpp"
#include "colour_tracker.hpp"
#include "gaze_controller.hpp"
#include "template_tracker.hpp"
#include "vision_pipeline.hpp"
#include "vision_settings.hpp"

namespace {

using cubsim::Image;
using cubsim::Vector;

constexpr const char* kObjectFields[] = {"x",      "y",      "depth", "root_x",    "root_y",
                                         "root_z", "colour", "hue",   "roundness", "area"};

vision::PinholeCamera camera_of(const Image& image) {
  vision::PinholeCamera c;
  c.fx = image.fx, c.fy = image.fy, c.cx = image.cx, c.cy = image.cy;
  c.camera_to_world = vision::from_pose(image.pose);
  c.size = cv::Size(static_cast<int>(image.width), static_cast<int>(image.height));
  return c;
}

cv::Mat3b pixels_of(Image& image) {
  return cv::Mat3b(static_cast<int>(image.height), static_cast<int>(image.width),
                   reinterpret_cast<cv::Vec3b*>(image.pixels.data()));
}

Image image_message(const cv::Mat& picture, const Image& like) {
  cv::Mat3b rgb;
  if (picture.channels() == 1)
    cv::cvtColor(picture, rgb, cv::COLOR_GRAY2RGB);
  else
    rgb = picture;
  Image out;
  out.width = static_cast<uint32_t>(rgb.cols), out.height = static_cast<uint32_t>(rgb.rows);
  out.channels = 3;
  out.pixels.assign(rgb.datastart, rgb.dataend);
  out.fx = like.fx, out.fy = like.fy, out.cx = like.cx, out.cy = like.cy;
  out.pose = like.pose;
  return out;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

class VisionPlugin : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    settings_ = vision::read_settings(host());
    // One thread: the figures are per core, and the simulator runs its plugins one after another
    // on one thread anyway; OpenCV's own workers would only compete with other runs.
    cv::setNumThreads(1);
    pipeline_ = std::make_unique<vision::VisionPipeline>(settings_.pipeline);
    gaze_ = std::make_unique<vision::GazeController>(settings_.gaze);
    const int32_t root = host().find_body(settings_.root_body);
    if (root < 0)
      throw std::runtime_error("vision: no body '" + settings_.root_body +
                               "' for the robot's root frame (set parameter root_body)");
    const auto& body = host().scene().bodies[root];
    std::array<double, 7> pose{};
    std::copy(body.pose, body.pose + 7, pose.begin());
    world_to_root_ = vision::from_pose(pose).inverse();
    if (!settings_.attend_colour.empty()) attend(settings_.attend_colour);
    if (!settings_.templates.file.empty()) {
      const cv::Mat1b picture = cv::imread(settings_.templates.file, cv::IMREAD_GRAYSCALE);
      if (picture.empty())
        throw std::runtime_error("vision: cannot read template_file '" + settings_.templates.file +
                                 "'");
      templates_ = std::make_unique<vision::TemplateTracker>(picture, settings_.templates.scales,
                                                             settings_.templates.angles);
      template_port_ = output<Vector>("/vision/template");
    }
    const std::string r = "/" + settings_.robot;
    left_ = input<Image>(r + "/cam/left");
    right_ = input<Image>(r + "/cam/right");
    head_state_ = input<Vector>(r + "/head/state");
    attend_port_ = input<cubsim::Text>("/vision/attend");
    objects_port_ = output<Vector>("/vision/objects");
    attention_port_ = output<Vector>("/vision/attention");
    gaze_port_ = output<Vector>("/vision/gaze");
    disparity_port_ = output<Image>("/vision/debug/disparity");
    edges_port_ = output<Image>("/vision/debug/edges");
    masks_port_ = output<Image>("/vision/debug/masks");
    if (settings_.gaze_enabled) head_command_ = output<cubsim::JointCommand>(r + "/head/command");
  }

  void step(double t, double) override {
    const double cpu_before = thread_cpu_seconds();
    step_frame();
    cpu_seconds_ += thread_cpu_seconds() - cpu_before;
    sim_seconds_ = t;
  }

  void step_frame() {
    if (auto asked = attend_port_.take_new()) attend(asked->payload.text);
    auto left = left_.take_new();
    auto right = right_.take_new();
    if (left) last_left_ = std::move(left->payload), have_left_ = true;
    if (right) last_right_ = std::move(right->payload), have_right_ = true;
    if ((left || right) && have_left_ && have_right_) process_frame();
    steer_gaze();
  }

  void stop() override {
    host().report("frames", static_cast<double>(frames_));
    host().report("frames_reused", static_cast<double>(frames_reused_));
    // Everything the plugin did (publishing and gaze included) per simulated second.
    host().report("cpu_s_per_sim_s", sim_seconds_ > 0 ? cpu_seconds_ / sim_seconds_ : 0.0);
    std::ostringstream stages;
    stages << "{";
    double total = 0;
    bool first = true;
    for (const auto& [stage, ms] : stage_totals_) {
      const double mean = frames_ ? ms / static_cast<double>(frames_) : 0;
      total += mean;
      stages << (first ? "" : ",") << "\"" << stage << "\":" << mean;
      first = false;
    }
    stages << "}";
    host().report_json("stage_ms", stages.str());
    host().report("frame_ms", total);
  }

 private:
  // `asked` is a colour class, `any` or `none`, optionally followed by an image position x y
  // (0-1 of the left image) near which to pick the object of that colour; or `look` and a head
  // posture: no object, the head goes there (to search for one out of view).
  void attend(const std::string& asked) {
    std::istringstream words(asked);
    std::string colour;
    words >> colour;
    if (colour == "none" || colour == "look") {
      tracker_.attend(vision::ColourTracker::kNone);
      if (gaze_) gaze_->look_at(colour == "none" ? settings_.gaze.home : posture(words, asked));
      return;
    }
    int index = vision::ColourTracker::kAny;
    for (size_t k = 0; k < settings_.pipeline.colours.size(); ++k)
      if (settings_.pipeline.colours[k].name == colour) index = static_cast<int>(k);
    if (index < 0 && !colour.empty() && colour != "any")
      throw std::runtime_error("vision: asked to attend colour '" + colour +
                               "', which is not one of the colours");
    std::optional<cv::Point2d> hint;
    double x = 0, y = 0;
    // Before the first image, the cameras' default size.
    const double width = last_left_.width ? last_left_.width : 320.0,
                 height = last_left_.height ? last_left_.height : 240.0;
    if (words >> x >> y) hint = cv::Point2d(x * width, y * height);
    tracker_.attend(index, hint);
  }

  // `look` is followed by a head posture: six motor positions in degrees, in gaze_home's order.
  static std::array<double, 6> posture(std::istringstream& words, const std::string& asked) {
    std::array<double, 6> p{};
    for (double& v : p)
      if (!(words >> v))
        throw std::runtime_error("vision: asked to '" + asked +
                                 "'; look needs six head positions in degrees (neck pitch, roll, "
                                 "yaw, eyes tilt, version, vergence)");
    return p;
  }

  // FNV-1a over both images' pixels: equal means the same pictures again.
  static uint64_t fingerprint(const Image& left, const Image& right) {
    uint64_t h = 1469598103934665603ull;
    for (const Image* image : {&left, &right})
      for (const uint8_t byte : image->pixels) h = (h ^ byte) * 1099511628211ull;
    return h;
  }

  // The cameras where they were for the last processed pair, to within a micrometre and a
  // microradian (the physics jitters a still head by far less).
  bool cameras_still(const Image& left, const Image& right) const {
    constexpr double kTolerance = 1e-6;
    for (size_t i = 0; i < 7; ++i)
      if (std::abs(left.pose[i] - last_poses_[i]) > kTolerance ||
          std::abs(right.pose[i] - last_poses_[7 + i]) > kTolerance)
        return false;
    return true;
  }

  void process_frame() {
    const cv::Mat3b left = pixels_of(last_left_), right = pixels_of(last_right_);
    const vision::PinholeCamera left_camera = camera_of(last_left_),
                                right_camera = camera_of(last_right_);
    if (settings_.reuse_unchanged) {
      const uint64_t print = fingerprint(last_left_, last_right_);
      if (last_frame_ && print == last_fingerprint_ && cameras_still(last_left_, last_right_)) {
        ++frames_reused_;
        publish_frame(*last_frame_, left, left_camera, right_camera, false);
        return;
      }
      last_fingerprint_ = print;
      std::copy_n(last_left_.pose.begin(), 7, last_poses_.begin());
      std::copy_n(last_right_.pose.begin(), 7, last_poses_.begin() + 7);
    }
    auto frame = std::make_shared<vision::StereoFrame>(
        pipeline_->process(left, right, left_camera, right_camera));
    ++frames_;
    for (const auto& [stage, ms] : frame->stage_ms) stage_totals_[stage] += ms;
    publish_frame(*frame, left, left_camera, right_camera, true);
    last_frame_ = std::move(frame);
  }

  void publish_frame(const vision::StereoFrame& frame, const cv::Mat3b& left,
                     const vision::PinholeCamera& left_camera,
                     const vision::PinholeCamera& right_camera, bool fresh) {
    publish_objects(frame, left_camera.size);
    const std::optional<size_t> attended = tracker_.update(frame.objects);
    publish_attention(frame, attended, left_camera, right_camera);
    if (templates_) track_template(left);
    if (!fresh) return;  // the debug pictures would be the last ones again
    // Drawn only for a reader (a plugin or --record): each costs a picture and two copies.
    if (!frame.disparity.empty() && disparity_port_.has_readers())
      disparity_port_.publish(image_message(
          vision::disparity_picture(frame.disparity, settings_.pipeline.disparity.max_disparity),
          last_left_));
    if (edges_port_.has_readers()) edges_port_.publish(image_message(frame.edges, last_left_));
    if (masks_port_.has_readers())
      masks_port_.publish(image_message(vision::masks_picture(frame), last_left_));
  }

  void publish_objects(const vision::StereoFrame& frame, const cv::Size& size) {
    Vector out;
    out.values.push_back(static_cast<double>(frame.objects.size()));
    out.names.push_back("count");
    for (size_t i = 0; i < frame.objects.size(); ++i) {
      const vision::SeenObject& o = frame.objects[i];
      const cv::Vec3d root = world_to_root_.apply(o.world);
      const double values[] = {o.image.x / size.width,
                               o.image.y / size.height,
                               o.found.depth,
                               root[0],
                               root[1],
                               root[2],
                               static_cast<double>(o.found.colour),
                               o.found.mean_hue,
                               o.found.roundness,
                               o.found.area};
      for (size_t f = 0; f < std::size(kObjectFields); ++f) {
        out.values.push_back(values[f]);
        out.names.push_back("object" + std::to_string(i) + "." + kObjectFields[f]);
      }
    }
    objects_port_.publish(out);
  }

  void publish_attention(const vision::StereoFrame& frame, const std::optional<size_t>& attended,
                         const vision::PinholeCamera& left, const vision::PinholeCamera& right) {
    target_.reset();
    if (!attended) return;
    const vision::SeenObject& o = frame.objects[*attended];
    const auto features = vision::attention_features(o, left.size, frame.objects.size(),
                                                     settings_.max_depth, settings_.max_objects);
    Vector attention;
    attention.values.assign(features.begin(), features.end());
    attention.names.assign(vision::kAttentionNames.begin(), vision::kAttentionNames.end());
    attention_port_.publish(attention);

    vision::TargetAngles angles;
    angles.left_x = std::atan((o.image.x - left.cx) / left.fx);
    angles.left_y = std::atan((o.image.y - left.cy) / left.fy);
    angles.right_x = angles.left_x, angles.right_y = angles.left_y;
    if (o.found.disparity > 0) {  // where the object's centre falls in the right eye
      const cv::Vec3d c = right.camera_to_world.inverse().apply(o.world);
      if (c[2] > 0)
        angles.right_x = std::atan(c[0] / c[2]), angles.right_y = std::atan(c[1] / c[2]);
    }
    target_ = angles;
    target_pixels_ = {o.image.x - left.cx, o.image.y - left.cy};
  }

  void track_template(const cv::Mat3b& left) {
    cv::Mat1b grey;
    cv::cvtColor(left, grey, cv::COLOR_RGB2GRAY);
    const vision::TemplateMatch m = templates_->match(grey, settings_.templates.min_score);
    Vector out;
    out.values = {m.found ? 1.0 : 0.0,
                  m.centre.x / left.cols,
                  m.centre.y / left.rows,
                  m.score,
                  m.scale,
                  m.angle};
    out.names = {"found", "x", "y", "score", "scale", "angle"};
    template_port_.publish(out);
  }

  void steer_gaze() {
    const auto state = head_state_.latest();
    if (!state || state->payload.values.size() < 6) return;
    std::array<double, 6> head{};
    std::copy_n(state->payload.values.begin(), 6, head.begin());
    constexpr double kRadians = 3.14159265358979323846 / 180.0;
    const double version = head[4] * kRadians, vergence = head[5] * kRadians;
    Vector gaze;
    gaze.values = {target_ ? 1.0 : 0.0,
                   target_ ? target_pixels_.x : 0.0,
                   target_ ? target_pixels_.y : 0.0,
                   vision::vergence_distance(vergence, version, settings_.baseline),
                   head[4],
                   head[5]};
    if (!std::isfinite(gaze.values[3])) gaze.values[3] = -1;
    gaze.names = {"tracking",          "error_x_px", "error_y_px",
                  "vergence_distance", "version",    "vergence"};
    gaze_port_.publish(gaze);
    if (!settings_.gaze_enabled) return;
    const std::array<double, 6> v = gaze_->velocities(head, target_);
    cubsim::JointCommand command;
    command.modes.assign(6, CUBSIM_JOINT_MODE_VELOCITY);
    command.values.assign(v.begin(), v.end());
    head_command_.publish(command);
  }

  vision::VisionSettings settings_;
  std::unique_ptr<vision::VisionPipeline> pipeline_;
  std::unique_ptr<vision::GazeController> gaze_;
  std::unique_ptr<vision::TemplateTracker> templates_;
  vision::ColourTracker tracker_;
  vision::RigidTransform world_to_root_;
  cubsim::Input<Image> left_, right_;
  cubsim::Input<Vector> head_state_;
  cubsim::Input<cubsim::Text> attend_port_;
  cubsim::Output<Vector> objects_port_, attention_port_, gaze_port_, template_port_;
  cubsim::Output<Image> disparity_port_, edges_port_, masks_port_;
  cubsim::Output<cubsim::JointCommand> head_command_;
  Image last_left_, last_right_;
  bool have_left_ = false, have_right_ = false;
  std::optional<vision::TargetAngles> target_;
  cv::Point2d target_pixels_;
  long long frames_ = 0, frames_reused_ = 0;
  double cpu_seconds_ = 0, sim_seconds_ = 0;
  uint64_t last_fingerprint_ = 0;
  std::array<double, 14> last_poses_{};
  std::shared_ptr<const vision::StereoFrame> last_frame_;
  std::map<std::string, double> stage_totals_;
};

}  // namespace

CUBSIM_PLUGIN(
    VisionPlugin, "vision", "1.0.0", CUBSIM_KIND_COGNITIVE,
    "stereo disparity, edges, closed contours, roundness, HSV colours, templates and gaze")
