// reaching: puts the hand point on a target with the learned inverse model (thesis 6.3.1).
//
// A 3-value Vector on /reaching/target (x, y, z in the robot's root frame, m) becomes one
// POSITION move of the five arm motors to the network's joint angles; an empty Vector sends
// the arm home. The move goes first to approach_height above the target, then down onto it,
// so that the arm comes to objects on a table from above instead of sweeping through the
// table's edge. /reaching/status tells whether the arm is moving and whether the last move is
// done. Keeping the target in view is the vision plugin's gaze; this plugin drives the arm only.
#include <algorithm>
#include <cmath>
#include <cubsim/nn/model_file.hpp>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <optional>

#include "reaching/arm_state.hpp"
#include "reaching/reaching_model.hpp"
#include "reaching/scene_limits.hpp"

namespace {

class ReachingPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    arm_ = reaching::make_arm(param<std::string>("arm", "right"));
    model_path_ = param<std::string>("model", "models/reaching_" + arm_.side + ".model");
    ref_speed_ = param<double>("ref_speed", 40.0);
    approach_height_ = param<double>("approach_height", 0.08);
    move_timeout_ = param<double>("move_timeout", 4.0);
    if (!(move_timeout_ > 0))
      throw std::runtime_error("parameter 'move_timeout' (s) must be positive");
    if (approach_height_ < 0 || approach_height_ > 0.3)
      throw std::runtime_error("parameter 'approach_height' must be 0 to 0.3 m");
    if (!(ref_speed_ > 0))
      throw std::runtime_error("parameter 'ref_speed' (deg/s) must be positive");
    const auto home = param<std::vector<double>>("home", {-30, 30, 0, 45, 0});
    if (home.size() != reaching::kArmJoints)
      throw std::runtime_error(
          "parameter 'home' needs 5 values (degrees): shoulder pitch, roll, "
          "yaw, elbow, wrist pronosupination");
    home_ = Eigen::Map<const Eigen::VectorXd>(home.data(), reaching::kArmJoints);
    model_.emplace(load_model());
    target_ = input<cubsim::Vector>("/reaching/target");
    state_ = input<cubsim::Vector>("/" + robot_ + "/" + arm_.part + "/state");
    command_ = output<cubsim::JointCommand>("/" + robot_ + "/" + arm_.part + "/command/reaching");
    status_ = output<cubsim::Vector>("/reaching/status");
  }

  void start() override {
    limits_ = reaching::arm_joint_limits(host().scene(), robot_, arm_);
    for (int j = 0; j < reaching::kArmJoints; ++j)
      if (model_->motors()[static_cast<size_t>(j)] != arm_.motors[j])
        throw std::runtime_error(model_path_ + ": the model was trained for motor '" +
                                 model_->motors()[static_cast<size_t>(j)] + "', not '" +
                                 arm_.motors[j] + "': use the model of the " + arm_.side + " arm");
  }

  void step(double t, double) override {
    if (auto target = target_.take_new()) accept(target->payload, t);
    if (moving_ && t > commanded_at_ + 0.025) {
      const auto state = state_.latest();
      const auto arm = state ? reaching::read_arm_state(arm_, state->payload) : std::nullopt;
      // A move the arm cannot finish (e.g. the hand pressing on the table) ends at the
      // timeout, so that whoever waits for `done` is not kept waiting for ever.
      const bool blocked = t - commanded_at_ > move_timeout_;
      if (blocked && !(arm && arm->done)) ++blocked_moves_;
      if ((arm && arm->done) || blocked) {
        if (approaching_) {
          approaching_ = false;
          move_to(model_->joints_for(target_xyz_), t);
        } else {
          moving_ = false, done_ = true;
        }
      }
    }
    publish_status();
  }

  void stop() override {
    host().report("targets", count_);
    host().report("blocked_moves", blocked_moves_);
    host().report_json("model", "\"" + model_path_ + "\"");
  }

  std::vector<uint8_t> save_state() override {
    cubsim::StateWriter out("reaching", 1);
    out.put(count_);
    out.put(static_cast<uint8_t>(moving_));
    out.put(static_cast<uint8_t>(done_));
    out.put(static_cast<uint8_t>(approaching_));
    out.put(target_xyz_.x()), out.put(target_xyz_.y()), out.put(target_xyz_.z());
    return out.bytes();
  }

  void load_state(const std::vector<uint8_t>& bytes) override {
    cubsim::StateReader in(bytes, "reaching", 1, 1);
    count_ = in.get<int32_t>();
    moving_ = in.get<uint8_t>() != 0;
    done_ = in.get<uint8_t>() != 0;
    approaching_ = in.get<uint8_t>() != 0;
    const double x = in.get<double>(), y = in.get<double>(), z = in.get<double>();
    target_xyz_ = {x, y, z};
  }

 private:
  reaching::ReachingModel load_model() {
    if (!std::filesystem::exists(model_path_))
      throw std::runtime_error("reaching model '" + model_path_ +
                               "' does not exist (paths are relative to the working directory; "
                               "run worlds from the repository root, or train one with "
                               "worlds/reaching_babble.world.xml)");
    return cubsim::nn::load_model<reaching::ReachingModel>(model_path_);
  }

  void accept(const cubsim::Vector& target, double t) {
    if (target.values.empty()) {
      approaching_ = false;
      return move_to(home_, t);
    }
    const size_t n = target.values.size();
    if ((n != 3 && n != 4) || !std::all_of(target.values.begin(), target.values.end(),
                                           [](double v) { return std::isfinite(v); })) {
      host().warn("reaching: ignored a target of " + std::to_string(n) +
                  " values: send x y z (m, root frame), optionally the approach height (m), "
                  "or no values to go home");
      return;
    }
    target_xyz_ = {target.values[0], target.values[1], target.values[2]};
    // A fourth value is this move's approach height: lifting a held object goes straight up,
    // where coming down on an object from above would throw it about.
    const double approach = n == 4 ? std::clamp(target.values[3], 0.0, 0.3) : approach_height_;
    ++count_;
    approaching_ = approach > 0;
    move_to(model_->joints_for(target_xyz_ + Eigen::Vector3d(0, 0, approach)), t);
  }

  void move_to(const Eigen::VectorXd& joints, double t) {
    const Eigen::VectorXd safe = joints.cwiseMax(limits_.low).cwiseMin(limits_.high);
    command_.publish(reaching::position_command(arm_, safe, ref_speed_));
    moving_ = true;
    done_ = false;
    commanded_at_ = t;
  }

  void publish_status() {
    status_.publish({{moving_ ? 1.0 : 0.0, done_ ? 1.0 : 0.0, target_xyz_.x(), target_xyz_.y(),
                      target_xyz_.z(), static_cast<double>(count_)},
                     {"moving", "done", "target_x", "target_y", "target_z", "count"}});
  }

  std::string robot_, model_path_;
  reaching::Arm arm_;
  double ref_speed_ = 40, approach_height_ = 0.08;
  bool approaching_ = false;
  double move_timeout_ = 4.0;
  int blocked_moves_ = 0;
  Eigen::VectorXd home_;
  std::optional<reaching::ReachingModel> model_;
  reaching::Range limits_;
  cubsim::Input<cubsim::Vector> target_, state_;
  cubsim::Output<cubsim::JointCommand> command_;
  cubsim::Output<cubsim::Vector> status_;
  int32_t count_ = 0;
  bool moving_ = false, done_ = false;
  double commanded_at_ = 0;
  Eigen::Vector3d target_xyz_ = Eigen::Vector3d::Zero();
};

}  // namespace

CUBSIM_PLUGIN(ReachingPlugin, "reaching", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Reaches a target point with the arm's learned inverse model")
