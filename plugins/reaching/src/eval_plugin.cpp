// reaching_eval: the thesis's reaching test (Figure 44). One object at a time is put at a
// random place on the table within reach; the target (its centre, from vision or from the
// simulator) goes to /reaching/target; when the reach is done the hand point's distance to
// the object is measured. Reports test_rmse (of the model on the babbling test samples),
// hand_error_median_m, hand_error_p95_m and babbling; writes reaching_eval.csv and the
// Figure 44 plot reaching_eval.png.
#include <algorithm>
#include <cubsim/nn/model_file.hpp>
#include <cubsim/plugin.hpp>
#include <fstream>
#include <optional>

#include "reaching/frames.hpp"
#include "reaching/hand_point.hpp"
#include "reaching/plots.hpp"
#include "reaching/training.hpp"

namespace {

enum class Phase { GoHome, Place, Look, Reach, Settle, Close, Lift, Open };

class EvalPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    arm_ = reaching::make_arm(param<std::string>("arm", "right"));
    trials_ = param<int>("trials", 62);
    object_name_ = param<std::string>("object", "target");
    target_source_ = param<std::string>("target_source", "ground_truth");
    if (target_source_ != "ground_truth" && target_source_ != "vision")
      throw std::runtime_error("parameter 'target_source' = '" + target_source_ +
                               "': use ground_truth or vision");
    region_low_ = xy_param("region_low", {0.16, -0.22});
    region_high_ = xy_param("region_high", {0.24, -0.08});
    table_top_ = param<double>("table_top", -0.06);
    look_time_ = param<double>("look_time", 1.0);
    settle_time_ = param<double>("settle_time", 0.3);
    reach_timeout_ = param<double>("reach_timeout", 6.0);
    if (trials_ < 1 || look_time_ < 0 || settle_time_ < 0 || !(reach_timeout_ > 0))
      throw std::runtime_error(
          "parameters trials and reach_timeout must be positive, "
          "look_time and settle_time >= 0");
    model_path_ = param<std::string>("model", "models/reaching_" + arm_.side + ".model");
    test_samples_path_ = param<std::string>("test_samples", "");
    babbling_ = param<std::string>("babbling", "ground_truth");
    grasp_ = param<bool>("grasp", false);
    lift_height_ = param<double>("lift_height", 0.08);
    if (grasp_ && !(lift_height_ > 0.01 && lift_height_ < 0.3))
      throw std::runtime_error("parameter 'lift_height' must be 0.01 to 0.3 m");
    const auto point = param<std::vector<double>>("hand_point", {});
    hand_point_ = reaching::default_hand_point(arm_);
    if (!point.empty() && point.size() != 3)
      throw std::runtime_error("parameter 'hand_point' needs 3 values (m, hand link frame)");
    if (point.size() == 3) hand_point_ = {point[0], point[1], point[2]};
    target_ = output<cubsim::Vector>("/reaching/target");
    status_ = input<cubsim::Vector>("/reaching/status");
    objects_ = input<cubsim::Vector>("/vision/objects");
    if (grasp_) {
      grasp_command_ = output<cubsim::Text>("/grasping/command");
      grasp_status_ = input<cubsim::Vector>("/grasping/status");
    }
  }

  void start() override {
    object_ = host().find_body(object_name_);
    if (object_ < 0)
      throw std::runtime_error("no object '" + object_name_ +
                               "' in the world: add it, or set parameter 'object'");
    root_ = host().find_body(robot_ + "/root_link");
    hand_ = host().find_body(robot_ + "/" + arm_.hand_link);
    if (root_ < 0 || hand_ < 0) throw std::runtime_error("no robot '" + robot_ + "' in the world");
    const cubsim_body& body = host().scene().bodies[object_];
    half_height_ = body.geom_count > 0 ? half_height_of(body.geoms[0]) : 0.02;
    report_test_rmse();
  }

  void step(double t, double) override {
    if (done_) return;
    const auto status = status_.latest();
    const bool reach_done = status && status->payload.values.size() >= 6 &&
                            status->payload.values[1] > 0.5 &&
                            static_cast<int>(status->payload.values[5]) == sent_;
    switch (phase_) {
      case Phase::GoHome:
        if (t - phase_started_ > 2.0) enter(Phase::Place, t);
        break;
      case Phase::Place:
        place_object();
        enter(Phase::Look, t);
        break;
      case Phase::Look:
        if (t - phase_started_ >= look_time_) send_target(t);
        break;
      case Phase::Reach:
        if (reach_done || t - phase_started_ > reach_timeout_) {
          timed_out_ += reach_done ? 0 : 1;
          enter(Phase::Settle, t);
        }
        break;
      case Phase::Settle:
        if (t - phase_started_ >= settle_time_) measure(t);
        break;
      case Phase::Close:
        if (hand_finished(2) || t - phase_started_ > 4.0) lift(t);
        break;
      case Phase::Lift:
        if (reach_done || t - phase_started_ > reach_timeout_) judge_lift(t);
        break;
      case Phase::Open:
        if (hand_finished(0) || t - phase_started_ > 4.0) next_trial(t);
        break;
    }
  }

  void stop() override { finish(); }

 private:
  std::pair<double, double> xy_param(const char* name, std::pair<double, double> fallback) {
    const auto v = param<std::vector<double>>(name, {});
    if (v.empty()) return fallback;
    if (v.size() != 2)
      throw std::runtime_error(std::string("parameter '") + name +
                               "' needs 2 values: x y (m, root frame)");
    return {v[0], v[1]};
  }

  static double half_height_of(const cubsim_geom& g) {
    if (g.shape == CUBSIM_SHAPE_SPHERE) return g.dims[0];
    if (g.shape == CUBSIM_SHAPE_BOX) return g.dims[2] / 2;
    return g.dims[1] / 2;  // cylinder: radius, length
  }

  void report_test_rmse() {
    const auto model = cubsim::nn::load_model<reaching::ReachingModel>(model_path_);
    if (test_samples_path_.empty()) return;
    const auto samples = reaching::read_samples_csv(test_samples_path_);
    if (samples.empty()) throw std::runtime_error(test_samples_path_ + ": no test samples");
    test_rmse_ = reaching::normalised_rmse(model, samples);
  }

  void enter(Phase phase, double t) {
    phase_ = phase;
    phase_started_ = t;
  }

  void place_object() {
    const double x = host().random_uniform(region_low_.first, region_high_.first);
    const double y = host().random_uniform(region_low_.second, region_high_.second);
    const reaching::HostPose root = host().body_pose(root_);
    const Eigen::Vector3d world = reaching::root_to_world(root, {x, y, table_top_ + half_height_});
    host().place_body(object_, {world.x(), world.y(), world.z(), 1, 0, 0, 0});
  }

  void send_target(double t) {
    const reaching::HostPose root = host().body_pose(root_);
    const auto o = host().body_pose(object_);
    truth_ = reaching::world_to_root(root, {o[0], o[1], o[2]});
    std::optional<Eigen::Vector3d> target = truth_;
    if (target_source_ == "vision") target = seen_object(t);
    if (!target) {
      if (t - phase_started_ < look_time_ + 2.0) return;  // keep looking a little longer
      ++not_seen_;
      return enter(Phase::Place, t);
    }
    target_xyz_ = *target;
    target_.publish({{target->x(), target->y(), target->z()}, {}});
    ++sent_;
    enter(Phase::Reach, t);
  }

  // The largest object vision sees (the only coloured one on the table).
  std::optional<Eigen::Vector3d> seen_object(double t) {
    const auto seen = objects_.latest();
    if (!seen || seen->stamp < t - 0.1 || seen->payload.values.empty()) return std::nullopt;
    const auto& v = seen->payload.values;
    const int count = static_cast<int>(v[0]);
    constexpr int kFields = 10;
    std::optional<Eigen::Vector3d> best;
    double best_area = 0;
    for (int i = 0; i < count && 1 + (i + 1) * kFields <= static_cast<int>(v.size()); ++i) {
      const double* o = &v[static_cast<size_t>(1 + i * kFields)];
      if (o[9] > best_area) best_area = o[9], best = Eigen::Vector3d(o[3], o[4], o[5]);
    }
    return best;
  }

  void measure(double t) {
    const reaching::HostPose root = host().body_pose(root_);
    const Eigen::Vector3d hand =
        reaching::point_in_root(root, host().body_pose(hand_), hand_point_);
    targets_.push_back(truth_);
    sent_targets_.push_back(target_xyz_);
    hands_.push_back(hand);
    if (grasp_) {
      grasp_command_.publish({"grasp"});
      return enter(Phase::Close, t);
    }
    next_trial(t);
  }

  // The grasping plugin's status says the hand finished moving into `state` (0 open, 2 closed)
  // after this phase began.
  bool hand_finished(int state) const {
    const auto s = grasp_status_.latest();
    return s && s->stamp > phase_started_ + 0.02 && s->payload.values.size() >= 2 &&
           static_cast<int>(s->payload.values[0]) == state && s->payload.values[1] > 0.5;
  }

  void lift(double t) {
    object_z_before_lift_ = host().body_pose(object_)[2];
    const Eigen::Vector3d up = target_xyz_ + Eigen::Vector3d(0, 0, lift_height_);
    target_.publish({{up.x(), up.y(), up.z()}, {}});
    ++sent_;
    enter(Phase::Lift, t);
  }

  // Lifted: the object rose with the hand by at least half the lift.
  void judge_lift(double t) {
    const double rise = host().body_pose(object_)[2] - object_z_before_lift_;
    lifted_.push_back(rise > lift_height_ / 2);
    grasp_command_.publish({"release"});
    enter(Phase::Open, t);
  }

  void next_trial(double t) {
    target_.publish({{}, {}});  // home again before the next object
    if (static_cast<int>(hands_.size()) >= trials_) {
      finish();
      host().request_stop(false, "reaching evaluation finished");
      return;
    }
    enter(Phase::GoHome, t);
  }

  void finish() {
    if (done_) return;
    done_ = true;
    host().report_json("babbling", "\"" + babbling_ + "\"");
    host().report_json("target_source", "\"" + target_source_ + "\"");
    if (test_rmse_) host().report("test_rmse", *test_rmse_);
    host().report("trials", static_cast<double>(hands_.size()));
    host().report("reach_timeouts", timed_out_);
    host().report("objects_not_seen", not_seen_);
    if (grasp_ && !lifted_.empty())
      host().report("lifted_rate",
                    static_cast<double>(std::count(lifted_.begin(), lifted_.end(), true)) /
                        static_cast<double>(lifted_.size()));
    if (hands_.empty()) return;
    std::vector<double> errors, target_errors;
    for (size_t i = 0; i < hands_.size(); ++i) {
      errors.push_back((hands_[i] - targets_[i]).norm());
      target_errors.push_back((sent_targets_[i] - targets_[i]).norm());
    }
    write_csv(errors);
    std::sort(errors.begin(), errors.end());
    std::sort(target_errors.begin(), target_errors.end());
    host().report("hand_error_median_m", errors[errors.size() / 2]);
    host().report("hand_error_p95_m",
                  errors[std::min(errors.size() - 1, errors.size() * 95 / 100)]);
    host().report("target_error_median_m", target_errors[target_errors.size() / 2]);
    reaching::plot_reach_results(host().output_dir() + "/reaching_eval.png", targets_, hands_);
    host().info("reaching_eval: " + std::to_string(hands_.size()) + " reaches, median hand error " +
                std::to_string(errors[errors.size() / 2]) + " m");
  }

  void write_csv(const std::vector<double>& errors) {
    std::ofstream out(host().output_dir() + "/reaching_eval.csv");
    out << "object_x,object_y,object_z,target_x,target_y,target_z,hand_x,hand_y,hand_z,error_m"
        << (grasp_ ? ",lifted\n" : "\n");
    for (size_t i = 0; i < hands_.size(); ++i) {
      out << targets_[i].x() << "," << targets_[i].y() << "," << targets_[i].z() << ","
          << sent_targets_[i].x() << "," << sent_targets_[i].y() << "," << sent_targets_[i].z()
          << "," << hands_[i].x() << "," << hands_[i].y() << "," << hands_[i].z() << ","
          << errors[i];
      if (grasp_) out << "," << (i < lifted_.size() && lifted_[i] ? 1 : 0);
      out << "\n";
    }
  }

  std::string robot_, object_name_, target_source_, model_path_, test_samples_path_, babbling_;
  reaching::Arm arm_;
  int trials_ = 62;
  std::pair<double, double> region_low_, region_high_;
  double table_top_ = -0.06, look_time_ = 1, settle_time_ = 0.3, reach_timeout_ = 6;
  double half_height_ = 0.02;
  bool grasp_ = false;
  double lift_height_ = 0.08, object_z_before_lift_ = 0;
  Eigen::Vector3d hand_point_;
  cubsim::Output<cubsim::Text> grasp_command_;
  cubsim::Input<cubsim::Vector> grasp_status_;
  std::vector<bool> lifted_;
  cubsim::Output<cubsim::Vector> target_;
  cubsim::Input<cubsim::Vector> status_, objects_;
  int32_t object_ = -1, root_ = -1, hand_ = -1;
  std::optional<double> test_rmse_;

  Phase phase_ = Phase::GoHome;
  double phase_started_ = 0;
  int sent_ = 0, timed_out_ = 0, not_seen_ = 0;
  bool done_ = false;
  Eigen::Vector3d truth_ = Eigen::Vector3d::Zero(), target_xyz_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> targets_, sent_targets_, hands_;
};

}  // namespace

CUBSIM_PLUGIN(EvalPlugin, "reaching_eval", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "The reaching test of thesis Figure 44: random objects, hand-to-object error")
