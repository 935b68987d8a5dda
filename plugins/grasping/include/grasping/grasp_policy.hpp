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
// turned into one by reinforcement comparison: an attempt that holds longer than the running
// average of recent attempts (or the full 250 ticks) is a success, any other a failure. Without
// the comparison every partial hold would reinforce whatever the hand did.
#ifndef GRASPING_GRASP_POLICY_HPP
#define GRASPING_GRASP_POLICY_HPP

#include <Eigen/Dense>
#include <cubsim/nn/jordan.hpp>
#include <cubsim/state.hpp>
#include <vector>

namespace grasping {

struct LearningSettings {
  double learning_rate = 4.0;
  double penalty_factor = 0.1;  // A_R-P's lambda: how strongly a penalty pushes away
  double exploration = 0.2;     // sd of the exploratory actions, in normalised units
  double baseline_rate = 0.2;   // how fast the running average of rewards follows them
  double min_exploration = 0.05;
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

  struct Step {
    cubsim::nn::MlpTrace trace;
    Eigen::VectorXd action;
    double exploration;
  };

  cubsim::nn::JordanNetwork network_;
  long attempts_trained_ = 0;
  double baseline_ = 0;
  std::vector<Step> episode_;
};

}  // namespace grasping

#endif  // GRASPING_GRASP_POLICY_HPP
