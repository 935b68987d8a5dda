// grasping: closes the iCub's hand on an object with a Jordan network driven by the hand's touch
// sensors and learns online by associative reward-penalty (thesis section 6.3.2).
//
// `grasp` runs the network every network_period seconds: its outputs are the finger targets, its
// inputs the touch flags and its own previous outputs. The sequence ends when a finger or thumb
// sensor triggers (the network answers that touch once more) or after max_network_steps; the
// grasp is done when the fingers have stopped. `release` plays the grasp's commands backwards to
// the posture the hand had when `grasp` arrived, which lets the object go. With learn=true, a
// reward on /grasping/reward (in [0, 1], 0 = dropped) trains the network on the last grasp and
// saves it to the model file.
#include <cubsim/nn/model_file.hpp>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <optional>

#include "grasping/finger_stop_rule.hpp"
#include "grasping/grasp_policy.hpp"
#include "grasping/hand_layout.hpp"
#include "grasping/hand_signals.hpp"

namespace grasping {

namespace {

enum class HandState { Open = 0, Closing = 1, Closed = 2, Releasing = 3 };

}  // namespace

class GraspingPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    hand_ = checked_hand(param<std::string>("hand", "right"));
    model_path_ = param<std::string>("model", "models/grasping_" + hand_ + ".model");
    learn_ = param<bool>("learn", false);
    save_model_ = param<bool>("save_model", learn_);
    learning_.learning_rate = param<double>("learning_rate", learning_.learning_rate);
    learning_.penalty_factor = param<double>("penalty_factor", learning_.penalty_factor);
    learning_.exploration = param<double>("exploration", learning_.exploration);
    learning_.min_exploration = param<double>("min_exploration", learning_.min_exploration);
    learning_.baseline_rate = param<double>("baseline_rate", learning_.baseline_rate);
    learning_.success_reward = param<double>("success_reward", learning_.success_reward);
    learning_.passes = param<int>("passes", learning_.passes);
    network_period_ = param<double>("network_period", 0.2);
    max_network_steps_ = param<int>("max_network_steps", 4);
    finger_speed_ = param<double>("finger_speed", 120.0);
    stopped_speed_ = param<double>("stopped_speed", 5.0);
    max_motion_time_ = param<double>("max_motion_time", 3.0);
    stopped_window_ = param<double>("stopped_window", 0.0);
    // A fixed posture instead of the network: the scripted baseline the learning is compared to.
    fixed_closure_ = param<std::vector<double>>("fixed_closure", {});
    if (!fixed_closure_.empty() && fixed_closure_.size() != kFingerMotors)
      throw std::invalid_argument(
          "grasping: fixed_closure needs 8 numbers in [0, 1] (Table 16's "
          "finger motors), or none to let the network grasp");
    check_settings();
    stop_rule_.emplace(stopped_speed_, stopped_window_);

    const std::string arm = "/" + robot_ + "/" + hand_ + "_arm";
    signals_.emplace(*this, arm + "/state", "/" + robot_ + "/skin/" + hand_ + "_hand",
                     sensor_names(hand_), finger_motor_names(hand_));
    command_in_ = input<cubsim::Text>("/" + instance() + "/command");
    reward_in_ = input<cubsim::Vector>("/" + instance() + "/reward");
    finger_command_ = output<cubsim::JointCommand>(arm + "/command/grasping");
    status_ = output<cubsim::Vector>("/" + instance() + "/status");
    rng_.seed(host().random_u64());
    load_or_create_policy();
  }

  void step(double sim_time, double /*dt*/) override {
    if (auto command = command_in_.take_new()) handle_command(command->payload.text, sim_time);
    if (auto reward = reward_in_.take_new()) handle_reward(reward->payload);
    if (state_ == HandState::Closing) close_step(sim_time);
    if (state_ == HandState::Releasing) release_step(sim_time);
    publish_status();
  }

  void stop() override {
    host().report("attempts_trained", static_cast<double>(policy_->attempts_trained()));
    host().report("grasps", grasps_);
  }

  std::vector<uint8_t> save_state() override {
    cubsim::StateWriter out("grasping", 1);
    policy_->save(out);
    return out.bytes();
  }

  void load_state(const std::vector<uint8_t>& bytes) override {
    cubsim::StateReader in(bytes, "grasping", 1, 1);
    policy_ = GraspPolicy::load(in);
  }

 private:
  std::string instance() { return host().instance_name(); }

  void check_settings() const {
    if (!(learning_.learning_rate > 0) || !(learning_.exploration > 0) ||
        !(learning_.min_exploration > 0) ||
        !(learning_.penalty_factor >= 0 && learning_.penalty_factor <= 1) ||
        !(learning_.baseline_rate > 0 && learning_.baseline_rate <= 1) ||
        !(learning_.success_reward >= 0 && learning_.success_reward <= 1) || learning_.passes < 1 ||
        learning_.passes > 1000)
      throw std::invalid_argument(
          "grasping: learning_rate, exploration and min_exploration must be > 0, penalty_factor "
          "and success_reward in [0, 1], baseline_rate in (0, 1] and passes in 1..1000");
    if (!(network_period_ > 0) || max_network_steps_ < 1 || !(finger_speed_ > 0) ||
        !(stopped_speed_ > 0) || !(max_motion_time_ > 0))
      throw std::invalid_argument(
          "grasping: network_period, finger_speed, stopped_speed and max_motion_time must be > 0 "
          "and max_network_steps >= 1");
    // A window as long as the motion limit would never see the fingers stop before it.
    if (stopped_window_ >= max_motion_time_)
      throw std::invalid_argument("grasping: 'stopped_window' (" + std::to_string(stopped_window_) +
                                  " s) must be shorter than 'max_motion_time' (" +
                                  std::to_string(max_motion_time_) + " s)");
  }

  void load_or_create_policy() {
    if (std::filesystem::exists(model_path_)) {
      policy_ = cubsim::nn::load_model<GraspPolicy>(model_path_);
      host().info("grasping: loaded " + model_path_ + " (" +
                  std::to_string(policy_->attempts_trained()) + " attempts trained)");
      return;
    }
    if (!learn_)
      throw std::runtime_error("grasping: model file '" + model_path_ +
                               "' does not exist; train one with worlds/grasping_train.world.xml "
                               "or set learn=true to start from random weights");
    policy_.emplace(rng_);
    host().info("grasping: no model at " + model_path_ + "; starting from random weights");
  }

  void handle_command(const std::string& text, double now) {
    if (text == "grasp") {
      start_posture_ = signals_->finger_positions_deg();
      if (start_posture_.empty())
        throw std::runtime_error("grasping: no state on /" + robot_ + "/" + hand_ +
                                 "_arm/state yet; is icub_control running?");
      sent_.clear();
      policy_->begin_attempt();
      network_steps_ = 0;
      next_network_time_ = now;
      begin_motion(now);
      ++grasps_;
      state_ = HandState::Closing;
    } else if (text == "release") {
      if (start_posture_.empty()) start_posture_ = signals_->finger_positions_deg();
      release_index_ = static_cast<int>(sent_.size()) - 1;
      next_network_time_ = now;
      begin_motion(now);
      state_ = HandState::Releasing;
    } else {
      host().warn("grasping: ignored command '" + text + "' (use grasp or release)");
    }
  }

  void handle_reward(const cubsim::Vector& reward) {
    if (!learn_) return;
    if (reward.values.size() != 1 || !(reward.values[0] >= 0 && reward.values[0] <= 1)) {
      host().warn("grasping: ignored a reward that is not one number in [0, 1]");
      return;
    }
    if (!policy_->learn(reward.values[0], learning_)) return;
    if (save_model_) cubsim::nn::save_model(model_path_, *policy_);
  }

  void close_step(double now) {
    const bool sequencing = network_steps_ < max_network_steps_ && !answered_touch_;
    if (sequencing && now + 1e-9 >= next_network_time_) {
      const Eigen::VectorXd touch = signals_->touch_flags();
      const bool finger_touch = touch.tail(kTouchSensors - 1).maxCoeff() > 0.5;
      Eigen::VectorXd targets = policy_->act(touch, learn_, policy_->exploration(learning_), rng_);
      if (!fixed_closure_.empty())
        targets = Eigen::Map<const Eigen::VectorXd>(fixed_closure_.data(), kFingerMotors);
      send(targets);
      sent_.push_back(targets);
      ++network_steps_;
      answered_touch_ = finger_touch;
      next_network_time_ = now + network_period_;
      begin_motion(now);
      return;
    }
    if (now + 1e-9 < next_network_time_ && sequencing) return;
    // The sequence is over: wait for the fingers to stop against the object or at their targets.
    if (fingers_stopped(now)) finish(HandState::Closed);
  }

  void release_step(double now) {
    if (now + 1e-9 < next_network_time_) return;
    if (release_index_ >= 0) {
      send(sent_[static_cast<size_t>(release_index_)]);
      --release_index_;
      next_network_time_ = now + network_period_;
      begin_motion(now);
      return;
    }
    if (!sent_to_start_) {
      send_degrees(start_posture_);
      sent_to_start_ = true;
      begin_motion(now);
      return;
    }
    if (fingers_stopped(now)) {
      finish(HandState::Open);
      sent_.clear();
    }
  }

  void begin_motion(double now) {
    motion_start_ = now;
    stop_rule_->restart();
  }

  bool fingers_stopped(double now) {
    const double moving_for = now - motion_start_;
    if (moving_for < 2 * network_period_) return false;
    return stop_rule_->stopped(now, signals_->finger_positions_deg(),
                               signals_->max_finger_speed_deg()) ||
           moving_for > max_motion_time_;
  }

  void finish(HandState state) {
    state_ = state;
    answered_touch_ = false;
    sent_to_start_ = false;
    done_ = true;
  }

  void send(const Eigen::VectorXd& normalised) {
    std::vector<double> degrees;
    for (int m = 0; m < kFingerMotors; ++m) degrees.push_back(to_degrees(m, normalised[m]));
    send_degrees(degrees);
  }

  void send_degrees(const std::vector<double>& degrees) {
    cubsim::JointCommand c;
    c.names = finger_motor_names(hand_);
    c.values = degrees;
    c.modes.assign(degrees.size(), CUBSIM_JOINT_MODE_POSITION);
    c.ref_speed.assign(degrees.size(), finger_speed_);
    finger_command_.publish(c);
    done_ = false;
  }

  void publish_status() {
    const int touching = signals_->touching();
    const bool holding = state_ == HandState::Closed && touching > 0;
    cubsim::Vector s;
    s.names = {"state", "done", "touching", "holding", "attempts_trained"};
    s.values = {static_cast<double>(static_cast<int>(state_)), done_ ? 1.0 : 0.0,
                static_cast<double>(touching), holding ? 1.0 : 0.0,
                static_cast<double>(policy_->attempts_trained())};
    status_.publish(s);
  }

  std::string robot_, hand_, model_path_;
  bool learn_ = false, save_model_ = false;
  LearningSettings learning_;
  double network_period_ = 0.2, finger_speed_ = 120, stopped_speed_ = 5, max_motion_time_ = 3;
  double stopped_window_ = 0;
  int max_network_steps_ = 4;
  std::vector<double> fixed_closure_;

  std::optional<HandSignals> signals_;
  cubsim::Input<cubsim::Text> command_in_;
  cubsim::Input<cubsim::Vector> reward_in_;
  cubsim::Output<cubsim::JointCommand> finger_command_;
  cubsim::Output<cubsim::Vector> status_;
  cubsim::nn::Rng rng_;
  std::optional<GraspPolicy> policy_;
  std::optional<FingerStopRule> stop_rule_;

  HandState state_ = HandState::Open;
  bool done_ = true, answered_touch_ = false, sent_to_start_ = false;
  int network_steps_ = 0, release_index_ = -1;
  double next_network_time_ = 0, motion_start_ = 0;
  std::vector<double> start_posture_;
  std::vector<Eigen::VectorXd> sent_;
  long grasps_ = 0;
};

}  // namespace grasping

CUBSIM_PLUGIN(grasping::GraspingPlugin, "grasping", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Touch-driven grasping: a Jordan network trained online by reward-penalty")
