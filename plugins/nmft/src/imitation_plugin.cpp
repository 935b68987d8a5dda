// The nmft_imitation plugin: the teacher–learner experiment of thesis section 4.1 (Figures 10,
// 11, 18, 19) on two simulated robots (robots/teacher_learner_robot.urdf).
//
// role = teacher: performs the actions of simulations 4–5 with its arms (JointCommand,
// POSITION mode, on /<robot>/command), first once each to demonstrate them, saying each
// action's word on /<robot>/word; then again in a shuffled order without the word, to test the
// learner. It publishes /<robot>/cue = [phase (0 demonstration, 1 test), trial, settled (0/1)]
// so that the learner knows when a posture is held. At the end of each test trial it compares
// the learner's joints (/<learner>/state) with its own and the learner's word with its own,
// and reports the imitation error and the share of actions named right.
//
// role = learner: reads the teacher's posture from /<teacher>/state once it is held, with the
// word it hears, as one object of 6 joint features + 1 word feature. When the test begins it
// forms its concept-models with NMFT (the word joining at half-time, as simulation 5) — one
// field per demonstrated action. In a test trial it categorises the teacher's posture (the
// field nearest to it), says that field's word on /<robot>/word, and imitates: it commands its
// own joints to the field's posture.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cubsim/plugin.hpp>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <random>

#include "nmft/lexicon.hpp"
#include "nmft/modelling_fields.hpp"
#include "nmft/simulations.hpp"
#include "nmft/teacher_robot.hpp"

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// The six arm joints in the order of the joint features (left arm, then right).
const std::vector<std::string>& arm_joints() {
  static const std::vector<std::string> names{"left_shoulder",  "left_upper_arm",  "left_elbow",
                                              "right_shoulder", "right_upper_arm", "right_elbow"};
  return names;
}

std::array<double, 6> angles_of(const nmft::TeacherPosture& p) {
  return {p.left[0], p.left[1], p.left[2], p.right[0], p.right[1], p.right[2]};
}

// The arm joints' positions from a joint state, in arm_joints() order.
std::optional<std::array<double, 6>> arm_angles(const cubsim::JointState& state) {
  std::array<double, 6> out{};
  for (size_t j = 0; j < 6; ++j) {
    const auto it = std::find(state.names.begin(), state.names.end(), arm_joints()[j]);
    if (it == state.names.end()) return std::nullopt;
    out[j] = state.position[static_cast<size_t>(it - state.names.begin())];
  }
  return out;
}

nmft::TeacherPosture posture_of(const std::array<double, 6>& a) {
  return {"observed", {a[0], a[1], a[2]}, {a[3], a[4], a[5]}};
}

cubsim::JointCommand position_command(const std::array<double, 6>& angles) {
  cubsim::JointCommand c;
  c.names = arm_joints();
  c.modes.assign(6, CUBSIM_JOINT_MODE_POSITION);
  c.values.assign(angles.begin(), angles.end());
  return c;
}

class ImitationPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    role_ = param<std::string>("role", "learner");
    if (role_ != "teacher" && role_ != "learner")
      throw std::runtime_error("parameter 'role' = '" + role_ + "': use teacher or learner");
    robot_ = param<std::string>("robot", role_);
    partner_ = param<std::string>("partner", role_ == "teacher" ? "learner" : "teacher");
    actions_ = param<int>("actions", 112);
    demo_hold_ = param<double>("demo_hold", 1.5);
    test_hold_ = param<double>("test_hold", 3.0);
    settle_ = param<double>("settle", 1.2);
    tolerance_deg_ = param<double>("tolerance_deg", 2.0);
    options_.flow_per_step = param<double>("flow_per_step", nmft::default_flow_per_step(5));
    options_.reseeding.enabled = param<bool>("reseed", true);
    nmft_steps_ = static_cast<long>(param<long long>("nmft_steps", 25000));
    stop_when_done_ = param<bool>("stop_when_done", true);
    if (actions_ < 1 || actions_ > 112)
      throw std::runtime_error("parameter 'actions' must be 1..112 (the thesis's 112 actions)");
    if (!(settle_ > 0) || !(demo_hold_ > settle_) || !(test_hold_ > settle_))
      throw std::runtime_error("need 0 < settle < demo_hold and settle < test_hold");
    seed_ = host().random_u64();

    command_ = output<cubsim::JointCommand>("/" + robot_ + "/command");
    word_out_ = output<cubsim::Text>("/" + robot_ + "/word");
    partner_state_ = input<cubsim::JointState>("/" + partner_ + "/state");
    partner_word_ = input<cubsim::Text>("/" + partner_ + "/word");
    if (role_ == "teacher") {
      cue_out_ = output<cubsim::Vector>("/" + robot_ + "/cue");
      own_state_ = input<cubsim::JointState>("/" + robot_ + "/state");
    } else {
      cue_in_ = input<cubsim::Vector>("/" + partner_ + "/cue");
    }
  }

  void start() override {
    std::mt19937_64 rng(seed_);
    if (role_ != "teacher") return;
    const auto all = nmft::two_arm_actions();
    for (int i = 0; i < actions_; ++i)
      shown_.push_back(all[static_cast<size_t>(i * 112 / actions_)]);
    lexicon_.emplace(actions_, rng);
    test_order_.resize(static_cast<size_t>(actions_));
    std::iota(test_order_.begin(), test_order_.end(), 0);
    std::shuffle(test_order_.begin(), test_order_.end(), rng);
  }

  void step(double sim_time, double) override {
    if (role_ == "teacher")
      teach(sim_time);
    else
      learn();
  }

  void stop() override {
    if (role_ == "teacher") {
      host().report("actions", actions_);
      host().report("tested", static_cast<double>(errors_.size()));
      if (!errors_.empty()) {
        const double worst = *std::max_element(errors_.begin(), errors_.end());
        const double mean = std::accumulate(errors_.begin(), errors_.end(), 0.0) /
                            static_cast<double>(errors_.size());
        const auto within = std::count_if(errors_.begin(), errors_.end(),
                                          [&](double e) { return e <= tolerance_deg_; });
        host().report("imitation_max_error_deg", worst);
        host().report("imitation_mean_error_deg", mean);
        host().report("imitated_within_tolerance_fraction",
                      static_cast<double>(within) / static_cast<double>(errors_.size()));
        host().report("named_fraction",
                      static_cast<double>(named_) / static_cast<double>(errors_.size()));
        host().report("teacher_posture_max_error_deg", teacher_error_deg_);
      }
    } else {
      host().report("observations", static_cast<double>(observed_.size()));
      for (const auto& [key, value] : nmft_metrics_) host().report("nmft_" + key, value);
    }
  }

 private:
  // ---- teacher ----
  void teach(double t) {
    const int n = actions_;
    const double demo_end = n * demo_hold_;
    int phase = 0, trial = 0;
    double into = 0;
    if (t < demo_end) {
      trial = static_cast<int>(t / demo_hold_);
      into = t - trial * demo_hold_;
    } else {
      phase = 1;
      trial = static_cast<int>((t - demo_end) / test_hold_);
      into = t - demo_end - trial * test_hold_;
    }
    const int slot = phase * n + trial;
    if (slot != current_slot_) {
      if (current_slot_ >= n) evaluate(test_order_[static_cast<size_t>(current_slot_ - n)]);
      current_slot_ = slot;
      if (phase == 1 && trial >= n) {
        if (!finished_ && stop_when_done_)
          host().request_stop(false, "teacher: every action demonstrated and tested");
        finished_ = true;
        return;
      }
      const int action = phase == 0 ? trial : test_order_[static_cast<size_t>(trial)];
      command_.publish(position_command(angles_of(shown_[static_cast<size_t>(action)])));
      word_out_.publish(
          {phase == 0 ? lexicon_->words().at(static_cast<size_t>(action)) : std::string()});
    }
    if (finished_) return;
    cue_out_.publish(
        {{static_cast<double>(phase), static_cast<double>(trial), into >= settle_ ? 1.0 : 0.0},
         {"phase", "trial", "settled"}});
  }

  void evaluate(int action) {
    const auto own = own_state_.latest();
    const auto learner = partner_state_.latest();
    if (!own || !learner) return;
    const auto mine = arm_angles(own->payload);
    const auto theirs = arm_angles(learner->payload);
    if (!mine || !theirs) throw std::runtime_error("teacher: a robot lacks the six arm joints");
    const auto target = angles_of(shown_[static_cast<size_t>(action)]);
    double worst = 0;
    for (size_t j = 0; j < 6; ++j) {
      worst = std::max(worst, std::abs((*mine)[j] - (*theirs)[j]) * kDeg);
      teacher_error_deg_ = std::max(teacher_error_deg_, std::abs((*mine)[j] - target[j]) * kDeg);
    }
    errors_.push_back(worst);
    const auto said = partner_word_.latest();
    named_ += said && said->payload.text == lexicon_->words().at(static_cast<size_t>(action));
  }

  // ---- learner ----
  void learn() {
    const auto cue = cue_in_.latest();
    if (!cue || cue->payload.values.size() < 3) return;
    const int phase = static_cast<int>(cue->payload.values[0]);
    const int trial = static_cast<int>(cue->payload.values[1]);
    const bool settled = cue->payload.values[2] > 0.5;
    if (phase == 1 && !fields_) form_concepts();
    if (!settled) return;
    const auto state = partner_state_.latest();
    if (!state) return;
    const auto angles = arm_angles(state->payload);
    if (!angles) throw std::runtime_error("learner: the teacher's state lacks the arm joints");
    const Eigen::VectorXd posture = nmft::joint_features(posture_of(*angles));
    if (phase == 0 && trial != last_trial_) {
      const auto word = partner_word_.latest();
      if (!word || word->payload.text.empty()) return;
      Eigen::VectorXd object(7);
      object << posture, nmft::Lexicon::feature_of(word->payload.text);
      observed_.push_back(object);
      heard_.push_back(word->payload.text);
      last_trial_ = trial;
    } else if (phase == 1 && trial != last_trial_ && fields_) {
      last_trial_ = trial;
      const std::vector<int> joints{0, 1, 2, 3, 4, 5};
      Eigen::VectorXd point = Eigen::VectorXd::Zero(7);
      point.head(6) = posture;
      const int k = nmft::nearest_row(*fields_, point, joints);
      const Eigen::VectorXd model = fields_->row(k).transpose();
      word_out_.publish(
          {heard_lexicon_->words().at(static_cast<size_t>(heard_lexicon_->nearest(model[6])))});
      command_.publish(position_command(angles_of(nmft::posture_from_joint_features(model))));
    }
  }

  void form_concepts() {
    if (observed_.empty())
      throw std::runtime_error("learner: the test began before any demonstration");
    nmft::SimulationSpec spec;
    spec.number = 0;
    spec.objects.resize(static_cast<Eigen::Index>(observed_.size()), 7);
    for (size_t i = 0; i < observed_.size(); ++i) spec.objects.row(i) = observed_[i].transpose();
    spec.category.resize(observed_.size());
    std::iota(spec.category.begin(), spec.category.end(), 0);
    spec.prototypes = spec.objects;
    spec.fields = static_cast<int>(observed_.size());
    spec.steps = nmft_steps_;
    spec.stages = {{0, 0, 6, "actions"}, {nmft_steps_ / 2, 6, 1, "word"}};
    heard_lexicon_.emplace(heard_);
    spec.lexicon = heard_lexicon_;
    spec.word_feature = 6;
    std::mt19937_64 rng(seed_);
    const nmft::SimulationResult result = nmft::run_simulation(spec, rng, options_);
    fields_ = result.fields;
    nmft_metrics_ = result.metrics;
    host().info("learner: " + std::to_string(observed_.size()) + " actions observed, " +
                std::to_string(static_cast<int>(result.metrics.at("models_found"))) +
                " concept-models formed");
  }

  std::string role_, robot_, partner_;
  int actions_ = 112;
  double demo_hold_ = 1.5, test_hold_ = 3.0, settle_ = 1.2, tolerance_deg_ = 2.0;
  nmft::RunOptions options_;
  long nmft_steps_ = 25000;
  bool stop_when_done_ = true;
  uint64_t seed_ = 0;

  cubsim::Output<cubsim::JointCommand> command_;
  cubsim::Output<cubsim::Text> word_out_;
  cubsim::Output<cubsim::Vector> cue_out_;
  cubsim::Input<cubsim::JointState> partner_state_, own_state_;
  cubsim::Input<cubsim::Text> partner_word_;
  cubsim::Input<cubsim::Vector> cue_in_;

  // teacher
  std::vector<nmft::TeacherPosture> shown_;
  std::optional<nmft::Lexicon> lexicon_;
  std::vector<int> test_order_;
  int current_slot_ = -1;
  bool finished_ = false;
  std::vector<double> errors_;
  int named_ = 0;
  double teacher_error_deg_ = 0;

  // learner
  std::vector<Eigen::VectorXd> observed_;
  std::vector<std::string> heard_;
  std::optional<nmft::Lexicon> heard_lexicon_;
  std::optional<Eigen::MatrixXd> fields_;
  std::map<std::string, double> nmft_metrics_;
  int last_trial_ = -1;
};

}  // namespace

CUBSIM_PLUGIN(
    ImitationPlugin, "nmft_imitation", "1.0.0", CUBSIM_KIND_COGNITIVE,
    "Teacher-learner imitation: NMFT categorises, names and imitates the teacher's posture")
