// The grasping network (thesis section 6.3.2, Figure 46) and its online trainer.
//
// A Jordan network: 6 touch inputs (0/1) + 8 state units -> 5 sigmoid hidden units -> 8 sigmoid
// outputs, the normalised finger motor positions of Table 16. The state units hold the previous
// outputs. During a grasp the outputs are the means of Gaussian exploratory actions; once the
// attempt has been scored, associative reward-penalty (Barto & Jordan 1987) moves every step's
// means towards a rewarded action and away from a penalised one, and the hidden layer learns by
// back-propagating that signal. No training patterns exist anywhere.
//
// A_R-P takes a success/failure reinforcement. The experiment's reward (ticks held / 250) is
// turned into one by reinforcement comparison: an attempt that holds the full 250 ticks, or
// longer than both the running average of recent attempts and `success_reward`, is a success,
// any other a failure. Without the comparison every partial hold would reinforce whatever the
// hand did; without the floor a 10-tick slip would count as a success while the average is low.
//
// One reward per attempt is scarce, so each attempt is learnt in `passes` A_R-P updates over
// the closing sequence, each pass recomputing the network's outputs from the recorded inputs
// and state units: a success pulls the outputs most of the way to the actions that held, without
// the overshoot one large step would give through the sigmoid units.
#ifndef GRASPING_GRASP_POLICY_HPP
#define GRASPING_GRASP_POLICY_HPP

#include <Eigen/Dense>
#include <cubsim/nn/jordan.hpp>
#include <cubsim/state.hpp>
#include <vector>

namespace grasping {

struct LearningSettings {
  double learning_rate = 1.0;
  double penalty_factor = 0.05;  // A_R-P's lambda: how strongly a penalty pushes away
  double exploration = 0.3;      // sd of the exploratory actions, in normalised units
  double baseline_rate = 0.2;    // how fast the running average of rewards follows them
  double min_exploration = 0.05;
  double success_reward = 0.4;  // a partial hold below this never counts as a success
  int passes = 10;              // A_R-P updates per attempt
};

class GraspPolicy {
 public:
  static constexpr const char* kKind = "grasping.jordan_arp";
  static constexpr uint32_t kVersion = 1;

  explicit GraspPolicy(cubsim::nn::Rng& rng);

  // A new grasp: the state units start from the open hand.
  void begin_attempt();
  // One network step: the finger targets (0..1) for these touch flags. With exploring set, the
  // action is drawn around the network's output and remembered for learning.
  Eigen::VectorXd act(const Eigen::VectorXd& touch, bool exploring, double exploration,
                      cubsim::nn::Rng& rng);
  // A_R-P on every step of the last attempt with reward r in [0, 1] (1 = held to the end, 0 =
  // dropped at once). Returns false when there was nothing to learn from.
  bool learn(double reward, const LearningSettings& settings);
  // Whether the reward counts as a success against the current baseline.
  bool is_success(double reward, const LearningSettings& settings) const;

  // The exploration sd shrinks as the running average reward grows (as Gullapalli's stochastic
  // real-valued units do): a hand that mostly holds its objects searches less.
  double exploration(const LearningSettings& settings) const;

  long attempts_trained() const { return attempts_trained_; }
  double reward_baseline() const { return baseline_; }
  const cubsim::nn::JordanNetwork& network() const { return network_; }

  void save(cubsim::StateWriter& out) const;
  static GraspPolicy load(cubsim::StateReader& in);

 private:
  GraspPolicy(cubsim::nn::JordanNetwork network, long attempts, double baseline);

  // The network's input at one closing step (touch flags and state units) and the action taken.
  struct Step {
    Eigen::VectorXd input;
    Eigen::VectorXd action;
    double exploration;
  };

  void update(double success, const LearningSettings& settings);

  cubsim::nn::JordanNetwork network_;
  long attempts_trained_ = 0;
  double baseline_ = 0;
  std::vector<Step> episode_;
};

}  // namespace grasping

#endif  // GRASPING_GRASP_POLICY_HPP
