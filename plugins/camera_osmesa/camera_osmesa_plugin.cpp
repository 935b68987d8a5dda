// camera_osmesa: the robot's eye cameras (and an optional free "wide" camera),
// rendered offscreen with OSMesa and published as RGB images with intrinsics,
// world pose and stamp. The host calls step at the rate of the <plugin>
// element; every call renders every camera.
#include <chrono>
#include <cubsim/plugin.hpp>
#include <cubsim/stage_clock.hpp>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "osmesa_context.hpp"
#include "pose_math.hpp"
#include "rgba_to_rgb.hpp"
#include "scene_renderer.hpp"
#include "screen.hpp"
#include "screen_feed.hpp"

namespace camera_osmesa {
namespace {

// The world pose of a camera: fixed in the world, or a sensor frame on a body.
struct Mount {
  int32_t body = -1;  // -1: fixed in the world
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
};

struct Camera {
  Mount mount;
  Intrinsics intrinsics;
  cubsim::Output<cubsim::Image> port;
  cubsim::Image image;
};

Eigen::Isometry3d pose_param(const std::vector<double>& v, const char* name) {
  if (v.size() != 6)
    throw std::runtime_error(std::string("camera_osmesa: parameter '") + name +
                             "' needs 6 numbers: x y z roll pitch yaw (metres, radians)");
  return from_xyz_rpy({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
}

// A camera placed like a robot link (x forward, z up) to its optical frame (z
// forward, y down).
Eigen::Isometry3d optical_from_link() {
  return from_xyz_rpy({0, 0, 0}, {-EIGEN_PI / 2, 0, -EIGEN_PI / 2});
}

}  // namespace

using cubsim::StageClock;

class CameraOsmesa : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    detail_.slices = param<int>("slices", detail_.slices);
    detail_.stacks = param<int>("stacks", detail_.stacks);
    check_tessellation(detail_, "slices", "stacks");
    robot_detail_.slices = param<int>("robot_slices", detail_.slices);
    robot_detail_.stacks = param<int>("robot_stacks", detail_.stacks);
    check_tessellation(robot_detail_, "robot_slices", "robot_stacks");
    render_unread_ = param<bool>("render_unread", false);
    cull_ = param<bool>("cull", true);
    if (param<bool>("eyes", true)) configure_eyes();
    if (host().has_param("wide_pose")) configure_wide();
    configure_screen();
    if (cameras_.empty())
      throw std::runtime_error("camera_osmesa: no camera to render: set eyes=true or wide_pose");
  }

  void start() override {
    context_ = std::make_unique<OsmesaContext>();
    context_->draw_into(rgba_, cameras_.front()->intrinsics.width,
                        cameras_.front()->intrinsics.height);
    std::vector<std::string> warnings;
    renderer_ = std::make_unique<SceneRenderer>(
        host().scene(), SceneDetail{detail_, robot_detail_, robot_}, Look{}, warnings);
    for (const auto& w : warnings) host().warn(w);
    if (screen_pose_)
      screen_ = std::make_unique<Screen>(*screen_pose_, screen_size_[0], screen_size_[1]);
    host().report("triangles", static_cast<double>(renderer_->triangle_count()));
  }

  void step(double sim_time, double) override {
    const auto begin = std::chrono::steady_clock::now();
    StageClock clock(stage_totals_);
    read_body_poses();
    renderer_->pose_bodies(body_poses_);
    clock.lap("pose");
    for (auto& camera : cameras_) {
      // A view nobody reads or records costs a render and serves no one (the wide view of a
      // run without --record, the eyes of a world without vision).
      if (!render_unread_ && !camera->port.has_readers()) {
        ++unread_skipped_;
        continue;
      }
      // One colour buffer for all cameras: cameras of one size keep the same
      // one current.
      context_->draw_into(rgba_, camera->intrinsics.width, camera->intrinsics.height);
      update_screen(sim_time);
      render(*camera, clock);
    }
    render_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    ++frames_;
  }

  void stop() override {
    host().report("frames", static_cast<double>(frames_));
    host().report("unread_views_skipped", static_cast<double>(unread_skipped_));
    if (frames_ > 1) host().report("mean_render_ms", 1000 * render_seconds_ / (frames_ - 1));
    report_stages();
    if (views_ > 0)
      host().report("mean_drawn_triangles", static_cast<double>(renderer_->drawn_triangles()) /
                                                static_cast<double>(views_));
    screen_.reset();
    renderer_.reset();
    context_.reset();
  }

 private:
  static void check_tessellation(const Tessellation& detail, const char* slices,
                                 const char* stacks) {
    if (detail.slices < 3 || detail.stacks < 2)
      throw std::runtime_error(std::string("camera_osmesa: '") + slices + "' must be >= 3 and '" +
                               stacks + "' >= 2 (got " + std::to_string(detail.slices) + " and " +
                               std::to_string(detail.stacks) + ")");
  }

  Intrinsics eye_intrinsics() {
    const int width = param<int>("width", 320), height = param<int>("height", 240);
    if (width <= 0 || height <= 0)
      throw std::runtime_error("camera_osmesa: 'width' and 'height' must be positive");
    Intrinsics k = intrinsics_from_fov(width, height, param<double>("fov", 50.0),
                                       param<double>("near", 0.04), param<double>("far", 100.0));
    k.fy = param<double>("fy", host().has_param("fx") ? param<double>("fx", k.fx) : k.fy);
    k.fx = param<double>("fx", k.fy);
    k.cx = param<double>("cx", k.cx);
    k.cy = param<double>("cy", k.cy);
    if (!(k.fx > 0 && k.fy > 0 && k.near > 0 && k.far > k.near))
      throw std::runtime_error("camera_osmesa: need fx, fy > 0 and 0 < near < far");
    return k;
  }

  void configure_eyes() {
    const Intrinsics k = eye_intrinsics();
    const std::string left = param<std::string>("left_sensor", "left_eye");
    const std::string right = param<std::string>("right_sensor", "right_eye");
    add_camera(find_sensor(left), k, "/" + robot_ + "/cam/left");
    add_camera(find_sensor(right), k, "/" + robot_ + "/cam/right");
  }

  Mount find_sensor(const std::string& name) {
    const cubsim_scene& scene = host().scene();
    std::ostringstream known;
    for (uint32_t i = 0; i < scene.sensor_count; ++i) {
      const cubsim_sensor& s = scene.sensors[i];
      if (std::string(s.type) != "camera") continue;
      if (s.model == robot_ && s.name == name) {
        if (s.body < 0)
          throw std::runtime_error("camera_osmesa: camera sensor '" + name + "' has no body");
        return {s.body, to_isometry(s.pose)};
      }
      known << " " << s.model << "/" << s.name;
    }
    const std::string list = known.str().empty() ? " none" : known.str();
    throw std::runtime_error("camera_osmesa: robot '" + robot_ + "' has no camera sensor '" + name +
                             "' (camera sensors in the scene:" + list +
                             "); set 'robot', 'left_sensor'/'right_sensor', or eyes=false");
  }

  void configure_wide() {
    const Eigen::Isometry3d placed =
        pose_param(param<std::vector<double>>("wide_pose", {}), "wide_pose");
    const auto size = param<std::vector<double>>("wide_size", {640, 480});
    if (size.size() != 2 || size[0] < 1 || size[1] < 1)
      throw std::runtime_error("camera_osmesa: 'wide_size' needs 2 positive numbers: width height");
    const Intrinsics k = intrinsics_from_fov(static_cast<int>(size[0]), static_cast<int>(size[1]),
                                             param<double>("wide_fov", 60.0), 0.04, 100.0);
    add_camera({-1, placed * optical_from_link()}, k, "/" + robot_ + "/cam/wide");
  }

  void configure_screen() {
    const bool has_image = host().has_param("screen_image");
    const bool has_video = host().has_param("screen_video");
    const bool has_port = host().has_param("screen_port");
    if (!host().has_param("screen_pose")) {
      if (has_image || has_video || has_port)
        throw std::runtime_error("camera_osmesa: a screen source needs 'screen_pose'");
      return;
    }
    if (has_image + has_video + has_port != 1)
      throw std::runtime_error(
          "camera_osmesa: a screen shows exactly one of "
          "'screen_image', 'screen_video', "
          "'screen_port'");
    screen_pose_ = pose_param(param<std::vector<double>>("screen_pose", {}), "screen_pose");
    screen_size_ = param<std::vector<double>>("screen_size", {0.4, 0.3});
    if (screen_size_.size() != 2 || !(screen_size_[0] > 0 && screen_size_[1] > 0))
      throw std::runtime_error(
          "camera_osmesa: 'screen_size' needs 2 positive "
          "numbers: width height");
    if (has_image) feed_ = ScreenFeed::still_image(param<std::string>("screen_image", ""));
    if (has_video) feed_ = ScreenFeed::video(param<std::string>("screen_video", ""));
    if (has_port) screen_port_ = input<cubsim::Image>(param<std::string>("screen_port", ""));
  }

  void add_camera(const Mount& mount, const Intrinsics& k, const std::string& port) {
    auto camera = std::make_unique<Camera>();
    camera->mount = mount;
    camera->intrinsics = k;
    camera->port = output<cubsim::Image>(port);
    camera->image.width = static_cast<uint32_t>(k.width);
    camera->image.height = static_cast<uint32_t>(k.height);
    camera->image.channels = 3;
    camera->image.fx = k.fx, camera->image.fy = k.fy, camera->image.cx = k.cx,
    camera->image.cy = k.cy;
    cameras_.push_back(std::move(camera));
  }

  void read_body_poses() {
    const cubsim_scene& scene = host().scene();
    body_poses_.resize(scene.body_count);
    for (uint32_t b = 0; b < scene.body_count; ++b)
      body_poses_[b] = to_isometry(host().body_pose(static_cast<int32_t>(b)).data());
  }

  // Screens are textured once per step; the texture is shared by every camera.
  void update_screen(double sim_time) {
    if (!screen_ || screen_updated_at_ == sim_time) return;
    screen_updated_at_ = sim_time;
    if (feed_) {
      if (auto frame = feed_->frame_at(sim_time))
        screen_->show(frame->data, frame->cols, frame->rows);
    } else if (auto received = screen_port_.take_new()) {
      const cubsim::Image& picture = received->payload;
      if (picture.channels != 3)
        throw std::runtime_error("camera_osmesa: the screen port '" + screen_port_.name() +
                                 "' must carry RGB images (3 channels)");
      screen_->show(picture.pixels.data(), static_cast<int>(picture.width),
                    static_cast<int>(picture.height));
    }
  }

  void render(Camera& camera, StageClock& clock) {
    const Eigen::Isometry3d world_from_camera =
        camera.mount.body < 0
            ? camera.mount.offset
            : body_poses_[static_cast<size_t>(camera.mount.body)] * camera.mount.offset;
    renderer_->render(camera.intrinsics, world_from_camera, screen_.get(), cull_);
    clock.lap("draw");
    renderer_->finish();
    clock.lap("finish");
    ++views_;
    rgba_to_rgb(rgba_, camera.image.pixels);
    clock.lap("convert");
    const PoseArray pose = to_pose(world_from_camera);
    std::copy(pose.begin(), pose.end(), camera.image.pose.begin());
    camera.port.publish(camera.image);
    clock.lap("publish");
  }

  // Mean CPU milliseconds per step of each stage, all cameras together (the first frame, which
  // compiles llvmpipe's shaders, included).
  void report_stages() {
    if (frames_ == 0) return;
    std::ostringstream stages;
    stages << "{";
    const char* separator = "";
    for (const auto& [stage, ms] : stage_totals_) {
      stages << separator << "\"" << stage << "\":" << ms / static_cast<double>(frames_);
      separator = ",";
    }
    stages << "}";
    host().report_json("stage_cpu_ms", stages.str());
  }

  std::string robot_;
  Tessellation detail_;
  Tessellation robot_detail_;  // the robot's own links (robot_slices, robot_stacks)
  std::vector<std::unique_ptr<Camera>> cameras_;
  std::vector<uint8_t> rgba_;  // OSMesa's colour buffer, shared by the cameras
  std::optional<Eigen::Isometry3d> screen_pose_;
  std::vector<double> screen_size_;
  std::optional<ScreenFeed> feed_;
  cubsim::Input<cubsim::Image> screen_port_;
  double screen_updated_at_ = -1;

  std::unique_ptr<OsmesaContext> context_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<Screen> screen_;
  std::vector<Eigen::Isometry3d> body_poses_;
  std::map<std::string, double> stage_totals_;
  double render_seconds_ = 0;
  long long frames_ = 0;
  bool render_unread_ = false;
  bool cull_ = true;
  long long views_ = 0;
  long long unread_skipped_ = 0;
};

}  // namespace camera_osmesa

CUBSIM_PLUGIN(camera_osmesa::CameraOsmesa, "camera_osmesa", "1.0.0", CUBSIM_KIND_SENSOR,
              "Eye cameras and a free wide camera rendered offscreen with "
              "OSMesa; a screen quad")
