// grasp_experiment: the thesis's grasping experiment (section 6.3.2.1) around the grasping plugin.
//
// Attempt after attempt it puts an object under the hand (host().place_body every tick, so that
// it rests there while the fingers close), sends `grasp`, lets gravity act once the hand has
// closed, and counts the ticks the object stays in the hand (hold_steps at most). The reward,
// held / hold_steps (0 when it falls at once), goes to /<grasping>/reward. Then `release`, and the
// object is parked back where the world file put it. Optionally the arm then moves with the
// object held (carry), as the task sequencer will do.
//
// mode=train cycles through the objects and positions for `attempts` attempts; mode=eval runs
// every object at every position `repeats` times and reports per object success_rate (held for
// hold_steps), carry_success_rate and mean_held_steps. Both write attempts.csv and the plots of
// Figures 48 and 49 into the output folder.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cubsim/plugin.hpp>
#include <map>
#include <optional>
#include <sstream>

#include "grasping/attempt_log.hpp"
#include "grasping/placement.hpp"

namespace grasping {

namespace {

enum class Phase {
  Waiting,
  Posing,
  Placing,
  Closing,
  Holding,
  Carrying,
  Releasing,
  Settling,
  Finished
};

struct TestObject {
  std::string name;
  int32_t body = -1;
  double top = 0;
  double bottom = 0;
  Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();  // its turn under the palm
  cubsim::Pose parking{};
};

std::map<std::string, double> named_values(const cubsim::Vector& v) {
  std::map<std::string, double> out;
  for (size_t i = 0; i < v.names.size() && i < v.values.size(); ++i) out[v.names[i]] = v.values[i];
  return out;
}

}  // namespace

class GraspExperiment : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    hand_ = param<std::string>("hand", "right");
    if (hand_ != "right" && hand_ != "left")
      throw std::invalid_argument("parameter 'hand' = '" + hand_ + "': use right or left");
    const std::string mode = param<std::string>("mode", "train");
    if (mode != "train" && mode != "eval")
      throw std::invalid_argument("parameter 'mode' = '" + mode + "': use train or eval");
    training_ = mode == "train";
    const std::string grasping = param<std::string>("grasping", "grasping");
    attempts_wanted_ = param<int>("attempts", 50);
    repeats_ = param<int>("repeats", 2);
    hold_steps_ = param<int>("hold_steps", 250);
    gap_ = param<double>("gap", 0.002);
    drop_distance_ = param<double>("drop_distance", 0.04);
    place_time_ = param<double>("place_time", 0.2);
    start_delay_ = param<double>("start_delay", 3.0);
    settle_time_ = param<double>("settle_time", 0.3);
    carry_client_ = param<std::string>("carry_client", "");
    carry_deg_ = param<std::vector<double>>("carry_motion", {-20.0, 0.0, 20.0});
    carry_speed_ = param<double>("carry_speed", 30.0);
    stop_when_done_ = param<bool>("stop_when_done", true);
    read_offsets(
        param<std::vector<double>>("offsets", {0, 0, 0.005, 0, -0.005, 0, 0, 0.005, 0, -0.005}));
    read_objects(param<std::vector<std::string>>("objects", {"cube"}));
    read_lying(param<std::vector<std::string>>("lying_objects", {}));
    read_support(param<std::string>("support", ""));
    read_support_schedule();
    read_support_arm();
    check_settings();

    hand_body_ = host().find_body(robot_ + "/" + (hand_ == "right" ? "r_hand" : "l_hand"));
    if (hand_body_ < 0)
      throw std::runtime_error("robot '" + robot_ + "' has no hand link " +
                               (hand_ == "right" ? "r_hand" : "l_hand") + " in this world");
    palm_ = icub_palm(hand_ == "right");
    command_ = output<cubsim::Text>("/" + grasping + "/command");
    reward_ = output<cubsim::Vector>("/" + grasping + "/reward");
    status_ = input<cubsim::Vector>("/" + grasping + "/status");
    if (!arm_client_.empty()) {
      arm_command_ =
          output<cubsim::JointCommand>("/" + robot_ + "/" + hand_ + "_arm/command/" + arm_client_);
      arm_state_ = input<cubsim::Vector>("/" + robot_ + "/" + hand_ + "_arm/state");
    }
    build_schedule();
    progress_ = isatty(STDERR_FILENO) != 0;
  }

  void start() override { wall_start_ = std::chrono::steady_clock::now(); }

  void step(double now, double /*dt*/) override {
    if (auto s = status_.latest()) status_values_ = named_values(s->payload);
    switch (phase_) {
      case Phase::Waiting:
        if (now >= start_delay_ && hand_is(0)) begin_attempt(now);
        break;
      case Phase::Posing:
        if (now - phase_start_ >= posing_time_) enter(Phase::Placing, now);
        break;
      case Phase::Placing:
        if (!supported_now_)
          place_current();
        else if (!placed_on_support_)
          place_on_support();
        hold_support();
        if (now - phase_start_ >= place_time_) {
          command_.publish(cubsim::Text{"grasp"});
          enter(Phase::Closing, now);
          seen_closing_ = false;
        }
        break;
      case Phase::Closing:
        if (!supported_now_) place_current();
        hold_support();
        if (status("state") == 1) seen_closing_ = true;
        if (seen_closing_ && hand_is(2)) {
          current_.touching = static_cast<int>(status("touching"));
          hold_reference_ = object_in_hand();
          current_.pushed = (object_in_hand() - placed_in_hand_).norm();
          if (supported_now_) host().place_body(support_->body, support_->parking);
          enter(Phase::Holding, now);
        }
        break;
      case Phase::Holding:
        hold_step(now);
        break;
      case Phase::Carrying:
        carry_step(now);
        break;
      case Phase::Releasing:
        if (now - phase_start_ > 0.05 && hand_is(0)) enter(Phase::Settling, now);
        break;
      case Phase::Settling:
        if (now - phase_start_ >= settle_time_) next_attempt(now);
        break;
      case Phase::Finished:
        break;
    }
  }

  void stop() override {
    if (phase_ != Phase::Finished) write_results();
  }

 private:
  void read_offsets(const std::vector<double>& flat) {
    offsets_ = checked_offsets(flat, "offsets");
  }

  static std::vector<Eigen::Vector2d> checked_offsets(const std::vector<double>& flat,
                                                      const std::string& name) {
    if (flat.empty() || flat.size() % 2 != 0)
      throw std::invalid_argument(
          "parameter '" + name +
          "' needs pairs of numbers (metres across the palm and towards the fingertips), e.g. "
          "\"0 0 0.01 0\"");
    std::vector<Eigen::Vector2d> out;
    for (size_t i = 0; i < flat.size(); i += 2) {
      // The reach puts the object's centre up to 3.5 cm towards the fingertips.
      if (std::abs(flat[i]) > 0.03 || std::abs(flat[i + 1]) > 0.04)
        throw std::invalid_argument("parameter '" + name +
                                    "': an offset beyond 3 cm across or 4 cm along puts the "
                                    "object outside the hand");
      out.emplace_back(flat[i], flat[i + 1]);
    }
    return out;
  }

  void read_objects(const std::vector<std::string>& names) {
    if (names.empty()) throw std::invalid_argument("parameter 'objects' names no object");
    const cubsim_scene& scene = host().scene();
    for (const std::string& name : names) {
      TestObject o;
      o.name = name;
      o.body = host().find_body(name);
      if (o.body < 0 || static_cast<uint32_t>(o.body) >= scene.body_count)
        throw std::runtime_error("parameter 'objects': the world has no object '" + name + "'");
      const cubsim_body& body = scene.bodies[o.body];
      if (body.is_static || std::string(body.model) != name)
        throw std::runtime_error("parameter 'objects': '" + name +
                                 "' is not a movable object of the world");
      o.top = top_height(body);
      o.bottom = bottom_depth(body);
      std::copy(std::begin(body.pose), std::end(body.pose), o.parking.begin());
      objects_.push_back(o);
    }
  }

  // Objects held under the palm lying on their back across it (not on the support, where every
  // object stands upright): a teddy bear held by its head would hang its body below the hand.
  void read_lying(const std::vector<std::string>& names) {
    for (const std::string& name : names) {
      const auto found = std::find_if(objects_.begin(), objects_.end(),
                                      [&](const TestObject& o) { return o.name == name; });
      if (found == objects_.end())
        throw std::invalid_argument("parameter 'lying_objects': '" + name +
                                    "' is not one of the 'objects'");
      found->turn = lying_on_back();
      const cubsim_body& body = host().scene().bodies[found->body];
      found->top = extent_along(body, found->turn.conjugate() * Eigen::Vector3d::UnitZ());
    }
  }

  // One training run may mix the grasp under the palm-down hand with the grasp of an object on
  // a table in the pose the reach leaves (`support_arm`, the arm's first 7 motors in degrees):
  // the arm is moved there, on the `arm_client` command port, for every table-top attempt,
  // and back to its start pose for the others.
  void read_support_arm() {
    support_arm_ = param<std::vector<double>>("support_arm", {});
    posing_speed_ = param<double>("posing_speed", 60.0);
    arm_client_ = param<std::string>("arm_client", carry_client_);
    if (!carry_client_.empty() && arm_client_ != carry_client_)
      throw std::invalid_argument(
          "parameters 'arm_client' and 'carry_client' must name the same "
          "icub_control command client");
    if (support_arm_.empty()) return;
    if (support_arm_.size() != kArmJoints)
      throw std::invalid_argument(
          "parameter 'support_arm' needs 7 numbers: the arm's shoulder pitch, roll, yaw, elbow, "
          "wrist prosup, pitch and yaw in degrees for the table-top attempts");
    if (!support_ || arm_client_.empty())
      throw std::invalid_argument(
          "parameter 'support_arm' needs a 'support' (the table top) and an 'arm_client' (the "
          "icub_control command client that moves the arm)");
    if (!(posing_speed_ > 0))
      throw std::invalid_argument("parameter 'posing_speed' must be > 0 (deg/s)");
  }

  // The table-top case: the object stands on `name`, a movable slab held under it while the hand
  // closes and taken away when gravity is let act, as when the hand has reached an object on a
  // table.
  void read_support(const std::string& name) {
    if (name.empty()) return;
    const cubsim_scene& scene = host().scene();
    TestObject s;
    s.name = name;
    s.body = host().find_body(name);
    if (s.body < 0 || static_cast<uint32_t>(s.body) >= scene.body_count)
      throw std::runtime_error("parameter 'support': the world has no object '" + name + "'");
    const cubsim_body& body = scene.bodies[s.body];
    if (body.is_static || std::string(body.model) != name)
      throw std::runtime_error("parameter 'support': '" + name +
                               "' is not a movable object of the world (a slab to stand the "
                               "objects on)");
    for (const TestObject& o : objects_)
      if (o.name == name)
        throw std::invalid_argument("parameter 'support': '" + name +
                                    "' is also one of the 'objects'");
    s.top = top_height(body);
    std::copy(std::begin(body.pose), std::end(body.pose), s.parking.begin());
    support_ = s;
  }

  // Which attempts stand on the support: those of `support_objects` in every `support_every`-th
  // round of the objects (1: every round), so that one training run mixes the table-top grasp
  // the reach delivers with the grasp under the hand. The table-top attempts may put their
  // objects elsewhere under the palm (`support_offsets`, `support_gap`): where the reach puts
  // the hand.
  void read_support_schedule() {
    support_every_ = param<int>("support_every", 1);
    const auto names = param<std::vector<std::string>>("support_objects", {});
    const auto offsets = param<std::vector<double>>("support_offsets", {});
    support_gap_ = param<double>("support_gap", gap_);
    const bool used =
        !names.empty() || !offsets.empty() || support_every_ != 1 || support_gap_ != gap_;
    if (used && !support_)
      throw std::invalid_argument(
          "parameters 'support_every', 'support_objects', 'support_offsets' and 'support_gap' "
          "need a 'support' (a movable slab to stand the objects on)");
    if (support_every_ < 1)
      throw std::invalid_argument("parameter 'support_every' must be >= 1 (1: every round)");
    if (!(support_gap_ >= 0 && support_gap_ < 0.02))
      throw std::invalid_argument("parameter 'support_gap' must lie in [0, 0.02) m");
    for (const TestObject& o : objects_)
      supported_.push_back(names.empty() ||
                           std::find(names.begin(), names.end(), o.name) != names.end());
    for (const std::string& name : names)
      if (std::none_of(objects_.begin(), objects_.end(),
                       [&](const TestObject& o) { return o.name == name; }))
        throw std::invalid_argument("parameter 'support_objects': '" + name +
                                    "' is not one of the 'objects'");
    support_offsets_ = offsets.empty() ? offsets_ : checked_offsets(offsets, "support_offsets");
  }

  // The schedule entry's object stands on the support in this attempt.
  bool on_support(int attempt) const {
    if (!support_) return false;
    const auto [object, position] = schedule_[static_cast<size_t>(attempt)];
    const int round = attempt / static_cast<int>(objects_.size());
    return supported_[static_cast<size_t>(object)] && (!training_ || round % support_every_ == 0);
  }

  void check_settings() const {
    if (attempts_wanted_ < 1 || repeats_ < 1 || hold_steps_ < 1)
      throw std::invalid_argument("parameters 'attempts', 'repeats' and 'hold_steps' must be >= 1");
    if (!(gap_ >= 0 && gap_ < 0.02) || !(drop_distance_ > 0) || !(place_time_ > 0) ||
        !(settle_time_ >= 0) || !(start_delay_ >= 0) || !(carry_speed_ > 0))
      throw std::invalid_argument(
          "parameters: gap must lie in [0, 0.02) m, drop_distance, place_time and carry_speed "
          "must be > 0, settle_time and start_delay >= 0");
    if (carry_deg_.size() != 3)
      throw std::invalid_argument(
          "parameter 'carry_motion' needs three numbers: degrees added "
          "to shoulder pitch, shoulder roll and elbow while carrying");
  }

  void build_schedule() {
    if (training_) {
      for (int k = 0; k < attempts_wanted_; ++k)
        schedule_.push_back(
            {k % static_cast<int>(objects_.size()),
             (k / static_cast<int>(objects_.size())) % static_cast<int>(offsets_.size())});
      return;
    }
    for (int o = 0; o < static_cast<int>(objects_.size()); ++o)
      for (int r = 0; r < repeats_; ++r)
        for (int p = 0; p < static_cast<int>(offsets_.size()); ++p) schedule_.push_back({o, p});
  }

  double status(const char* name) const {
    const auto found = status_values_.find(name);
    return found == status_values_.end() ? -1 : found->second;
  }
  bool hand_is(int state) const { return status("state") == state && status("done") == 1; }

  void enter(Phase phase, double now) {
    phase_ = phase;
    phase_start_ = now;
  }

  void begin_attempt(double now) {
    const auto [object, position] = schedule_[static_cast<size_t>(next_)];
    current_ = Attempt{};
    current_.number = next_ + 1;
    current_.object = objects_[static_cast<size_t>(object)].name;
    current_.position = position;
    placed_on_support_ = false;
    supported_now_ = on_support(next_);
    current_.on_support = supported_now_;
    enter(pose_arm() ? Phase::Posing : Phase::Placing, now);
  }

  // Moves the arm to the attempt's pose (with `support_arm`); false when it is there already.
  bool pose_arm() {
    if (support_arm_.empty()) return false;
    if (start_arm_.empty()) start_arm_ = arm_positions();
    const std::vector<double>& wanted = supported_now_ ? support_arm_ : start_arm_;
    if (posed_on_support_ == supported_now_) return false;
    const std::vector<double> now = arm_positions();
    double largest = 0;
    for (size_t i = 0; i < kArmJoints; ++i)
      largest = std::max(largest, std::abs(wanted[i] - now[i]));
    cubsim::JointCommand c;
    c.names = arm_joint_names();
    c.values = wanted;
    c.modes.assign(c.names.size(), CUBSIM_JOINT_MODE_POSITION);
    c.ref_speed.assign(c.names.size(), posing_speed_);
    arm_command_.publish(c);
    posed_on_support_ = supported_now_;
    // The move's time at the mean speed, and time for the arm to settle.
    posing_time_ = largest / posing_speed_ + 0.5;
    return true;
  }

  std::vector<std::string> arm_joint_names() const {
    const std::string s = hand_ == "right" ? "r_" : "l_";
    return {s + "shoulder_pitch", s + "shoulder_roll", s + "shoulder_yaw", s + "elbow",
            s + "wrist_prosup",   s + "wrist_pitch",   s + "wrist_yaw"};
  }

  std::vector<double> arm_positions() {
    const auto state = arm_state_.latest();
    if (!state) throw std::runtime_error("grasp_experiment: no arm state to pose the arm");
    const std::map<std::string, double> arm = named_values(state->payload);
    std::vector<double> out;
    for (const std::string& n : arm_joint_names()) out.push_back(arm.at(n + ".position"));
    return out;
  }

  const TestObject& current_object() const {
    return objects_[static_cast<size_t>(schedule_[static_cast<size_t>(next_)].first)];
  }

  void place_current() {
    const TestObject& o = current_object();
    const Eigen::Vector2d offset = offsets_[static_cast<size_t>(schedule_[next_].second)];
    host().place_body(
        o.body, pose_under_palm(host().body_pose(hand_body_), palm_, o.top, gap_, offset, o.turn));
    placed_in_hand_ = object_in_hand();
  }

  // Table-top case: the object is put once, at rest, on the slab under the palm; from then on
  // only the slab is held and the object is free.
  void place_on_support() {
    const TestObject& o = current_object();
    const size_t position = static_cast<size_t>(schedule_[next_].second);
    const Eigen::Vector2d offset = support_offsets_[position % support_offsets_.size()];
    const cubsim::Pose pose =
        upright_pose_under_palm(host().body_pose(hand_body_), palm_, o.top, support_gap_, offset);
    support_pose_ = support_pose_under(pose, o.bottom, support_->top);
    host().place_body(support_->body, support_pose_);
    host().place_body(o.body, pose);
    placed_in_hand_ = object_in_hand();
    placed_on_support_ = true;
  }

  void hold_support() {
    if (supported_now_) host().place_body(support_->body, support_pose_);
  }

  // How far the palm's normal leans from straight down: the table-top case stands the objects
  // upright, so a tilted palm meets their tops at a slant.
  double palm_tilt_deg() {
    const cubsim::Pose h = host().body_pose(hand_body_);
    const Eigen::Quaterniond q(h[3], h[4], h[5], h[6]);
    const double down = -(q.normalized() * palm_.normal).z();
    return std::acos(std::clamp(down, -1.0, 1.0)) * 180.0 / M_PI;
  }

  // The object's centre in the hand's frame.
  Eigen::Vector3d object_in_hand() {
    const cubsim::Pose h = host().body_pose(hand_body_);
    const cubsim::Pose o = host().body_pose(current_object().body);
    const Eigen::Quaterniond q(h[3], h[4], h[5], h[6]);
    return q.normalized().conjugate() * Eigen::Vector3d(o[0] - h[0], o[1] - h[1], o[2] - h[2]);
  }
  // The object has left the hand when it has moved away from where it sat in the hand.
  bool object_lost() { return (object_in_hand() - hold_reference_).norm() > drop_distance_; }

  void hold_step(double now) {
    if (object_lost()) {
      score(now);
      return;
    }
    if (++current_.held_steps < hold_steps_) return;
    if (!carry_client_.empty()) {
      start_carry(now);
      return;
    }
    score(now);
  }

  void start_carry(double now) {
    const auto state = arm_state_.latest();
    if (!state) throw std::runtime_error("grasp_experiment: no arm state for the carry test");
    const std::map<std::string, double> arm = named_values(state->payload);
    const std::string s = hand_ == "right" ? "r_" : "l_";
    carry_names_ = {s + "shoulder_pitch", s + "shoulder_roll", s + "elbow"};
    carry_home_.clear();
    for (const std::string& n : carry_names_) carry_home_.push_back(arm.at(n + ".position"));
    send_arm(1.0);
    carry_out_ = true;
    double largest = 0;
    for (double d : carry_deg_) largest = std::max(largest, std::abs(d));
    carry_leg_time_ = largest / carry_speed_ + 0.3;
    enter(Phase::Carrying, now);
  }

  void send_arm(double amount) {
    cubsim::JointCommand c;
    c.names = carry_names_;
    for (size_t i = 0; i < carry_names_.size(); ++i)
      c.values.push_back(carry_home_[i] + amount * carry_deg_[i]);
    c.modes.assign(c.names.size(), CUBSIM_JOINT_MODE_POSITION);
    c.ref_speed.assign(c.names.size(), carry_speed_);
    arm_command_.publish(c);
  }

  void carry_step(double now) {
    // While the arm moves the object may swing; judge it against the hand, as while holding.
    const bool lost = object_lost();
    if (lost || (!carry_out_ && now - phase_start_ >= carry_leg_time_)) {
      current_.carried = !lost;
      if (lost) send_arm(0.0);
      score(now);
      return;
    }
    if (carry_out_ && now - phase_start_ >= carry_leg_time_) {
      send_arm(0.0);
      carry_out_ = false;
      phase_start_ = now;
    }
  }

  void score(double now) {
    current_.grabbed = current_.held_steps >= hold_steps_;
    current_.reward = static_cast<double>(current_.held_steps) / hold_steps_;
    reward_.publish(cubsim::Vector{{current_.reward}, {"reward"}});
    log_.add(current_);
    // Written after every attempt, so that a long run that is stopped keeps its record.
    log_.write_csv(host().output_dir() + "/attempts.csv");
    show_progress();
    command_.publish(cubsim::Text{"release"});
    enter(Phase::Releasing, now);
  }

  void next_attempt(double now) {
    log_.set_last_released(object_lost());
    host().place_body(current_object().body, current_object().parking);
    ++next_;
    if (next_ >= static_cast<int>(schedule_.size())) {
      write_results();
      phase_ = Phase::Finished;
      if (stop_when_done_) host().request_stop(false, "grasping experiment finished");
      return;
    }
    if (hand_is(0))
      begin_attempt(now);
    else
      enter(Phase::Waiting, now);
  }

  void show_progress() const {
    if (!progress_) return;
    std::fprintf(stderr, "\rgrasping %s: attempt %d/%zu (%s, position %d): held %d/%d   ",
                 training_ ? "training" : "evaluation", current_.number, schedule_.size(),
                 current_.object.c_str(), current_.position, current_.held_steps, hold_steps_);
    if (current_.number == static_cast<int>(schedule_.size())) std::fprintf(stderr, "\n");
  }

  void write_results() {
    const std::string dir = host().output_dir();
    log_.write_csv(dir + "/attempts.csv");
    if (!log_.attempts().empty()) {
      log_.write_reward_plot(dir + "/reward_per_attempt.png");
      log_.write_count_plot(dir + "/objects_used_grabbed_lost.png");
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    host().report("attempts", static_cast<double>(log_.attempts().size()));
    host().report("wall_time_s", wall);
    host().report("sim_time_s", host().sim_time());
    host().report("palm_tilt_deg", palm_tilt_deg());
    host().report("attempts_trained", status("attempts_trained"));
    int grabbed = 0;
    for (const Attempt& a : log_.attempts()) grabbed += a.grabbed ? 1 : 0;
    host().report("grabbed", grabbed);
    host().report("lost", static_cast<double>(log_.attempts().size()) - grabbed);
    report_per_object();
  }

  void report_per_object() {
    for (const TestObject& o : objects_) {
      int n = 0, held = 0, carried = 0, released = 0, last = 0, last_held = 0;
      int on_table = 0, table_held = 0;
      double steps = 0, pushed = 0;
      for (const Attempt& a : log_.attempts()) {
        if (a.object != o.name) continue;
        ++n;
        on_table += a.on_support ? 1 : 0;
        table_held += a.on_support && a.grabbed ? 1 : 0;
        pushed += a.pushed;
        held += a.grabbed ? 1 : 0;
        carried += a.carried ? 1 : 0;
        released += a.released ? 1 : 0;
        steps += a.held_steps;
      }
      // Training: how the last ten attempts on this object went.
      for (auto a = log_.attempts().rbegin(); a != log_.attempts().rend() && last < 10; ++a)
        if (a->object == o.name) {
          ++last;
          last_held += a->grabbed ? 1 : 0;
        }
      if (n == 0) continue;
      std::ostringstream json;
      json << "{\"attempts\": " << n << ", \"success_rate\": " << double(held) / n
           << ", \"mean_held_steps\": " << steps / n
           << ", \"release_rate\": " << double(released) / n
           << ", \"mean_pushed_m\": " << pushed / n
           << ", \"last_10_success_rate\": " << double(last_held) / std::max(last, 1);
      if (!carry_client_.empty()) json << ", \"carry_success_rate\": " << double(carried) / n;
      if (on_table > 0 && on_table < n)
        json << ", \"table_attempts\": " << on_table
             << ", \"table_success_rate\": " << double(table_held) / on_table
             << ", \"hand_success_rate\": " << double(held - table_held) / (n - on_table);
      json << "}";
      host().report_json(o.name, json.str());
    }
  }

  std::string robot_, hand_, carry_client_, arm_client_;
  bool training_ = true, stop_when_done_ = true, progress_ = false;
  int attempts_wanted_ = 50, repeats_ = 2, hold_steps_ = 250;
  double gap_ = 0.002, drop_distance_ = 0.04, place_time_ = 0.3, start_delay_ = 3,
         settle_time_ = 0.5, carry_speed_ = 30;
  std::vector<double> carry_deg_;
  std::vector<Eigen::Vector2d> offsets_;
  std::vector<TestObject> objects_;
  std::vector<std::pair<int, int>> schedule_;  // object, position per attempt
  int32_t hand_body_ = -1;
  PalmFrame palm_;

  cubsim::Output<cubsim::Text> command_;
  cubsim::Output<cubsim::Vector> reward_;
  cubsim::Input<cubsim::Vector> status_;
  cubsim::Output<cubsim::JointCommand> arm_command_;
  cubsim::Input<cubsim::Vector> arm_state_;
  std::map<std::string, double> status_values_;

  Phase phase_ = Phase::Waiting;
  double phase_start_ = 0;
  bool seen_closing_ = false, carry_out_ = false, placed_on_support_ = false;
  double carry_leg_time_ = 0;
  std::vector<std::string> carry_names_;
  std::vector<double> carry_home_;
  int next_ = 0;
  Attempt current_;
  Eigen::Vector3d hold_reference_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d placed_in_hand_ = Eigen::Vector3d::Zero();
  std::optional<TestObject> support_;
  int support_every_ = 1;
  double support_gap_ = 0.002;
  std::vector<bool> supported_;  // per object: stands on the support in its table rounds
  std::vector<Eigen::Vector2d> support_offsets_;
  bool supported_now_ = false;
  static constexpr size_t kArmJoints = 7;
  std::vector<double> support_arm_, start_arm_;  // the arm's poses: table-top attempts, others
  double posing_speed_ = 60, posing_time_ = 0;
  bool posed_on_support_ = false;
  cubsim::Pose support_pose_{};
  AttemptLog log_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace grasping

CUBSIM_PLUGIN(grasping::GraspExperiment, "grasp_experiment", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "The grasping experiment: objects under the hand, grasp, hold test, reward")
