// reaching_babble: motor babbling, then training of the reaching network (thesis 6.3.1).
//
// The arm goes to `postures` random postures of its five reaching joints; after each move has
// settled, the hand point is located — from the simulator (mode ground_truth) or in the eye
// images by stereo template matching (mode vision) — and the sample (x, y, z) -> joints is
// kept. Then the 3-10-5 network is trained (Table 15), saved to `model`, and the figures and
// plots (Figures 41, 42) go to the report and the output folder.
#include <chrono>
#include <cmath>
#include <cubsim/nn/model_file.hpp>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "reaching/arm_state.hpp"
#include "reaching/babbling_plan.hpp"
#include "reaching/frames.hpp"
#include "reaching/hand_finder.hpp"
#include "reaching/hand_point.hpp"
#include "reaching/outlier_filter.hpp"
#include "reaching/plots.hpp"
#include "reaching/progress.hpp"
#include "reaching/scene_limits.hpp"
#include "reaching/training.hpp"

namespace {

using reaching::BabbleSample;

// What `work` returns, its duration added to `seconds`.
template <class Work>
auto timed(double& seconds, Work work) {
  const auto begin = std::chrono::steady_clock::now();
  auto result = work();
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

class BabblePlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    arm_ = reaching::make_arm(param<std::string>("arm", "right"));
    mode_ = param<std::string>("mode", "ground_truth");
    if (mode_ != "ground_truth" && mode_ != "vision" && mode_ != "templates")
      throw std::runtime_error("parameter 'mode' = '" + mode_ +
                               "': use ground_truth, vision or templates");
    postures_ = param<int>("postures", 5000);
    if (postures_ < 2) throw std::runtime_error("parameter 'postures' must be at least 2");
    box_ = reaching::default_babbling_box();
    box_.low = vector_param("babble_low", box_.low);
    box_.high = vector_param("babble_high", box_.high);
    hand_point_ = hand_point_param();
    ref_speed_ = param<double>("ref_speed", 90.0);
    settle_time_ = param<double>("settle_time", 0.03);
    start_time_ = param<double>("start_time", 2.5);
    move_timeout_ = param<double>("move_timeout", 3.0);
    if (!(ref_speed_ > 0) || settle_time_ < 0 || start_time_ < 0 || !(move_timeout_ > 0))
      throw std::runtime_error(
          "parameters ref_speed and move_timeout must be positive, settle_time and start_time >= "
          "0");
    samples_in_ = param<std::string>("samples_in", "");
    samples_out_ = param<std::string>("samples_out", "babbling_" + mode_ + ".csv");
    model_path_ = param<std::string>("model", "");
    train_ = param<bool>("train", true);
    resume_ = param<bool>("resume", true);
    settings_.train_size = param<int>("train_size", 0);  // 0: half the samples kept
    if (settings_.train_size < 0)
      throw std::runtime_error("parameter 'train_size' must be >= 0 (0: half the samples kept)");
    settings_.iterations = param<int>("iterations", 50000);
    settings_.learning_rate = param<double>("learning_rate", 0.05);
    settings_.momentum = param<double>("momentum", 0.0);
    settings_.hidden = param<int>("hidden", 10);
    settings_.seed = host().random_u64();
    reject_outliers_ = param<bool>("reject_outliers", mode_ == "vision");
    outlier_settings_.max_residual_ratio =
        param<double>("outlier_ratio", outlier_settings_.max_residual_ratio);
    if (!(outlier_settings_.max_residual_ratio > 1))
      throw std::runtime_error(
          "parameter 'outlier_ratio' must exceed 1 (times the median forward-model residual)");
    const reaching::HandFinderSettings vision = vision_settings();
    if (mode_ == "vision") {
      if (vision.template_files.empty())
        throw std::runtime_error(
            "mode vision needs parameter 'templates' (hand template PNGs; cut them with mode "
            "templates, see plugins/reaching/README.md)");
      finder_ = std::make_unique<reaching::HandFinder>(vision);
      if (param<bool>("compare_stereo", false)) {
        reaching::HandFinderSettings earlier = vision;
        earlier.method = reaching::StereoMethod::template_pairs;
        earlier_finder_ = std::make_unique<reaching::HandFinder>(earlier);
      }
    }
    template_dir_ = param<std::string>("template_dir", "");
    template_size_ = param<int>("template_size", 40);
    if (mode_ == "templates") {
      if (template_dir_.empty())
        throw std::runtime_error("mode templates needs parameter 'template_dir' (a folder)");
      if (template_size_ < 8 || template_size_ > 200)
        throw std::runtime_error("parameter 'template_size' must be 8 to 200 pixels");
      std::filesystem::create_directories(template_dir_);
      train_ = false;
    }

    command_ = output<cubsim::JointCommand>("/" + robot_ + "/" + arm_.part + "/command/reaching");
    state_ = input<cubsim::Vector>("/" + robot_ + "/" + arm_.part + "/state");
    left_ = input<cubsim::Image>("/" + robot_ + "/cam/left");
    right_ = input<cubsim::Image>("/" + robot_ + "/cam/right");
  }

  void start() override {
    limits_ = reaching::arm_joint_limits(host().scene(), robot_, arm_);
    reaching::check_babbling_box(box_, limits_, arm_.motors);
    root_ = body("/root_link");
    hand_ = body("/" + arm_.hand_link);
    if (!samples_in_.empty()) {
      samples_ = reaching::read_samples_csv(samples_in_);
      host().info("reaching_babble: " + std::to_string(samples_.size()) + " samples from " +
                  samples_in_);
      finish();
    }
  }

  void step(double t, double) override {
    if (finished_ || t < start_time_) return;
    if (!progress_) {
      progress_ = std::make_unique<reaching::Progress>("babbling", postures_);
      wall_start_ = std::chrono::steady_clock::now();
    }
    auto state = state_.latest();
    if (!state) return;
    const auto arm = reaching::read_arm_state(arm_, state->payload);
    if (!arm)
      throw std::runtime_error("/" + robot_ + "/" + arm_.part + "/state lacks the arm motors");
    if (!moving_) return next_posture(t);
    const bool settled = arm->done && t >= move_started_ + 0.02;
    if (settled && !settled_at_) settled_at_ = t;
    if (t - move_started_ > move_timeout_) {
      ++timeouts_;
      return next_posture(t);
    }
    if (!settled_at_ || t < *settled_at_ + settle_time_) return;
    measure(t, arm->positions);
  }

  void stop() override {
    host().report("postures", attempted_);
    host().report("samples", static_cast<double>(samples_seen_ ? *samples_seen_ : samples_.size()));
    host().report("timeouts", timeouts_);
    host().report("hand_not_found", not_found_);
    if (mode_ == "templates") host().report("templates_written", templates_written_);
    host().report_json("babbling", "\"" + mode_ + "\"");
    if (babble_seconds_ > 0) host().report("babbling_sim_seconds", babble_seconds_);
  }

 private:
  Eigen::VectorXd vector_param(const char* name, const Eigen::VectorXd& fallback) {
    const auto v = param<std::vector<double>>(name, {});
    if (v.empty()) return fallback;
    if (v.size() != 5)
      throw std::runtime_error(std::string("parameter '") + name +
                               "' needs 5 values (degrees): shoulder pitch, roll, yaw, elbow, "
                               "wrist pronosupination");
    return Eigen::Map<const Eigen::VectorXd>(v.data(), 5);
  }

  Eigen::Vector3d hand_point_param() {
    const auto v = param<std::vector<double>>("hand_point", {});
    if (v.empty()) return reaching::default_hand_point(arm_);
    if (v.size() != 3)
      throw std::runtime_error("parameter 'hand_point' needs 3 values: x y z (m) in the hand link");
    return {v[0], v[1], v[2]};
  }

  reaching::HandFinderSettings vision_settings() {
    reaching::HandFinderSettings s;
    s.template_files = param<std::vector<std::string>>("templates", {});
    s.scales = param<std::vector<double>>("template_scales", s.scales);
    s.min_score = param<double>("template_min_score", s.min_score);
    s.max_row_offset = param<double>("max_row_offset", s.max_row_offset);
    s.method = reaching::stereo_method_named(param<std::string>("stereo", "patch_stereo"));
    s.search_radius = param<double>("search_radius", s.search_radius);
    s.min_stereo_score = param<double>("min_stereo_score", s.min_stereo_score);
    s.max_left_right_error = param<double>("max_left_right_error", s.max_left_right_error);
    const auto offset = param<std::vector<double>>("depth_offset", {});
    if (offset.size() > 1 || (offset.size() == 1 && !(std::abs(offset[0]) < 0.5)))
      throw std::runtime_error(
          "parameter 'depth_offset' needs one value under 0.5 m (or none: the templates' own)");
    if (!offset.empty()) s.depth_offset = offset[0];
    if (s.search_radius < 0 || !(s.min_stereo_score > 0 && s.min_stereo_score < 1) ||
        !(s.max_left_right_error > 0))
      throw std::runtime_error(
          "parameters search_radius must be >= 0, min_stereo_score within (0, 1) and "
          "max_left_right_error positive");
    return s;
  }

  int32_t body(const std::string& link) {
    const int32_t index = host().find_body(robot_ + link);
    if (index < 0)
      throw std::runtime_error("no body '" + robot_ + link +
                               "' in the scene: check parameter robot");
    return index;
  }

  void next_posture(double t) {
    if (attempted_ >= postures_) return finish_babbling(t);
    if (plan_.empty())
      plan_ =
          reaching::babbling_postures(box_, postures_, [this] { return host().random_uniform(); });
    const Eigen::VectorXd& posture = plan_[static_cast<size_t>(attempted_)];
    command_.publish(reaching::position_command(arm_, posture, ref_speed_));
    ++attempted_;
    moving_ = true;
    move_started_ = t;
    settled_at_.reset();
    progress_->update(attempted_);
  }

  void measure(double t, const Eigen::VectorXd& joints) {
    const reaching::HostPose root = host().body_pose(root_);
    const Eigen::Vector3d truth =
        reaching::point_in_root(root, host().body_pose(hand_), hand_point_);
    if (mode_ == "templates") return cut_template(t, root, truth);
    std::optional<Eigen::Vector3d> seen = truth;
    if (finder_) {
      const auto left = left_.latest();
      const auto right = right_.latest();
      if (!left || !right || left->stamp < *settled_at_ || right->stamp < *settled_at_)
        return;  // wait for a frame rendered after the arm settled
      seen = timed(finder_seconds_, [&] { return finder_->locate(left->payload, right->payload); });
      if (seen) seen = reaching::world_to_root(root, *seen);
      if (earlier_finder_) compare_earlier(left->payload, right->payload, root, truth);
    }
    if (seen)
      samples_.push_back({*seen, truth, joints});
    else
      ++not_found_;
    next_posture(t);
  }

  // The earlier stereo method on the same images, for its time and its error beside the new one.
  void compare_earlier(const cubsim::Image& left, const cubsim::Image& right,
                       const reaching::HostPose& root, const Eigen::Vector3d& truth) {
    const auto seen =
        timed(earlier_finder_seconds_, [&] { return earlier_finder_->locate(left, right); });
    ++compared_;
    if (seen) earlier_errors_.push_back((reaching::world_to_root(root, *seen) - truth).norm());
  }

  // Template mode: the left eye's view of the hand, centred on the hand point's projection, and
  // how far behind the surface stereo sees there the hand point lies (depth_offsets.csv).
  void cut_template(double t, const reaching::HostPose& root, const Eigen::Vector3d& truth) {
    const auto left = left_.latest();
    const auto right = right_.latest();
    if (!left || !right || left->stamp < *settled_at_ || right->stamp < *settled_at_) return;
    const Eigen::Vector3d world = reaching::root_to_world(root, truth);
    const auto pixel = reaching::project(left->payload, world);
    const std::string name = arm_.side + "_hand_" + std::to_string(templates_written_) + ".png";
    const auto offset = pixel ? reaching::measure_depth_offset(left->payload, right->payload,
                                                               *pixel, template_size_, world)
                              : std::nullopt;
    if (offset && reaching::save_template(left->payload, *pixel, template_size_,
                                          template_dir_ + "/" + name)) {
      ++templates_written_;
      depth_offsets_.emplace_back(name, *offset);
    } else {
      ++not_found_;
    }
    next_posture(t);
  }

  void write_depth_offsets() const {
    const std::string path = template_dir_ + "/depth_offsets.csv";
    std::ofstream out(path);
    out << "file,offset_m\n";
    for (const auto& [file, offset] : depth_offsets_) out << file << "," << offset << "\n";
    if (!out) throw std::runtime_error(path + ": cannot write the templates' depth offsets");
  }

  void finish_babbling(double t) {
    babble_seconds_ = t - start_time_;
    progress_.reset();
    host().info("reaching_babble: " + std::to_string(samples_.size()) + " samples from " +
                std::to_string(attempted_) + " postures in " + std::to_string(babble_seconds_) +
                " s of simulated time");
    if (mode_ != "templates")
      reaching::write_samples_csv(host().output_dir() + "/" + samples_out_, samples_);
    else
      write_depth_offsets();
    host().report(
        "babbling_wall_seconds",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count());
    if (finder_) report_vision_error("");
    finish();
  }

  // Vision's hand point against the truth, over the samples (`prefix` names which).
  void report_vision_error(const std::string& prefix) {
    if (samples_.empty()) return;
    std::vector<double> errors;
    for (const BabbleSample& s : samples_) errors.push_back((s.measured - s.ground_truth).norm());
    std::sort(errors.begin(), errors.end());
    host().report(prefix + "vision_error_median_m", errors[errors.size() / 2]);
    host().report(prefix + "vision_error_p95_m", errors[errors.size() * 95 / 100]);
    if (!prefix.empty() || !finder_) return;
    host().report("depth_offset_m", finder_->depth_offset());
    const double looked = static_cast<double>(samples_.size() + static_cast<size_t>(not_found_));
    host().report("stereo_ms_per_posture", 1000 * finder_seconds_ / looked);
    if (!earlier_finder_ || compared_ == 0) return;
    host().report("earlier_stereo_ms_per_posture", 1000 * earlier_finder_seconds_ / compared_);
    host().report("stereo_speedup", earlier_finder_seconds_ / finder_seconds_);
    host().report("earlier_hand_found", static_cast<double>(earlier_errors_.size()));
    if (earlier_errors_.empty()) return;
    std::sort(earlier_errors_.begin(), earlier_errors_.end());
    host().report("earlier_vision_error_median_m", earlier_errors_[earlier_errors_.size() / 2]);
    host().report("earlier_vision_error_p95_m", earlier_errors_[earlier_errors_.size() * 95 / 100]);
  }

  void finish() {
    finished_ = true;
    if (train_) train_network();
    host().request_stop(false, "reaching babbling finished");
  }

  // Vision's samples seen at the wrong place are dropped before training (outlier_filter.hpp).
  void drop_inconsistent_samples() {
    const auto filtered = reaching::reject_inconsistent(samples_, limits_, outlier_settings_);
    host().report("outliers_rejected", static_cast<double>(filtered.rejected));
    host().report("forward_residual_median_m", filtered.median_residual_m);
    host().info("reaching_babble: " + std::to_string(filtered.rejected) + " of " +
                std::to_string(samples_.size()) +
                " samples disagree with the others' forward model and are dropped");
    samples_ = filtered.kept;
    if (finder_) report_vision_error("kept_");
  }

  void train_network() {
    samples_seen_ = samples_.size();
    if (reject_outliers_) drop_inconsistent_samples();
    if (settings_.train_size <= 0) settings_.train_size = static_cast<int>(samples_.size() / 2);
    if (static_cast<int>(samples_.size()) <= settings_.train_size)
      throw std::runtime_error("only " + std::to_string(samples_.size()) +
                               " samples for train_size " + std::to_string(settings_.train_size) +
                               ": lower train_size or babble more postures");
    std::vector<std::string> motors(arm_.motors.begin(), arm_.motors.end());
    const std::string out = host().output_dir();
    const std::string model =
        model_path_.empty() ? out + "/reaching_" + arm_.side + ".model" : model_path_;
    // Nothing trained is lost: an existing model goes on learning from where it stopped.
    std::optional<reaching::ReachingModel> previous;
    if (resume_ && std::filesystem::exists(model)) {
      previous.emplace(cubsim::nn::load_model<reaching::ReachingModel>(model));
      host().info("reaching_babble: resuming training from " + model);
    }
    reaching::Progress progress("training", settings_.iterations);
    const reaching::TrainingResult result = reaching::train_reaching(
        samples_, limits_, motors, settings_, [&](long i) { progress.update(i); },
        previous ? &*previous : nullptr);
    host().report("resumed", previous ? 1.0 : 0.0);
    cubsim::nn::save_model(model, result.model);
    const std::vector<BabbleSample> test(samples_.begin() + settings_.train_size, samples_.end());
    reaching::plot_rmse_curve(out + "/reaching_rmse.png", result.curve);
    reaching::plot_joint_fit(out + "/reaching_joints.png", result.model, test);
    host().report("train_samples", settings_.train_size);
    host().report("test_samples", static_cast<double>(test.size()));
    host().report("iterations", static_cast<double>(settings_.iterations));
    host().report("learning_rate", settings_.learning_rate);
    host().report("train_rmse", result.train_rmse);
    host().report("test_rmse", result.test_rmse);
    std::string joints = "{";
    for (int j = 0; j < reaching::kArmJoints; ++j)
      joints += (j ? ",\"" : "\"") + reaching::joint_labels()[j] +
                "\":" + std::to_string(result.joint_test_rmse[j]);
    host().report_json("joint_test_rmse", joints + "}");
    host().report("training_seconds", result.seconds);
    host().report_json("model", "\"" + model + "\"");
    host().info("reaching_babble: test RMSE " + std::to_string(result.test_rmse) + " (train " +
                std::to_string(result.train_rmse) + ") after " +
                std::to_string(settings_.iterations) + " iterations in " +
                std::to_string(result.seconds) + " s; model saved to " + model);
  }

  std::string robot_, mode_, samples_in_, samples_out_, model_path_;
  reaching::Arm arm_;
  int postures_ = 5000;
  reaching::Range box_, limits_;
  Eigen::Vector3d hand_point_;
  double ref_speed_ = 90, settle_time_ = 0.03, start_time_ = 2.5, move_timeout_ = 3;
  bool train_ = true, resume_ = true;
  reaching::TrainingSettings settings_;
  bool reject_outliers_ = false;
  std::optional<size_t> samples_seen_;
  reaching::OutlierFilterSettings outlier_settings_;
  std::unique_ptr<reaching::HandFinder> finder_, earlier_finder_;
  double finder_seconds_ = 0, earlier_finder_seconds_ = 0;
  int compared_ = 0;
  std::vector<double> earlier_errors_;
  std::vector<std::pair<std::string, double>> depth_offsets_;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  cubsim::Output<cubsim::JointCommand> command_;
  cubsim::Input<cubsim::Vector> state_;
  cubsim::Input<cubsim::Image> left_, right_;
  int32_t root_ = -1, hand_ = -1;

  std::vector<Eigen::VectorXd> plan_;
  std::vector<BabbleSample> samples_;
  std::unique_ptr<reaching::Progress> progress_;
  std::string template_dir_;
  int template_size_ = 40, templates_written_ = 0;
  int attempted_ = 0, timeouts_ = 0, not_found_ = 0;
  bool moving_ = false, finished_ = false;
  double move_started_ = 0, babble_seconds_ = 0;
  std::optional<double> settled_at_;
};

}  // namespace

CUBSIM_PLUGIN(BabblePlugin, "reaching_babble", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "Motor babbling of one arm and training of the reaching network")
