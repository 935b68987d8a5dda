// The goal selection network (thesis Figure 59): the seven attention features of the attended
// object and the two parametric biases of the heard command in, 15 sigmoid hidden units, one
// sigmoid output per goal (idle, reach, grasp, drop). The chosen goal is the most active output.
#ifndef CUBSIM_ENACTIVE_GOAL_NETWORK_HPP
#define CUBSIM_ENACTIVE_GOAL_NETWORK_HPP

#include <Eigen/Dense>
#include <array>
#include <cubsim/nn/mlp.hpp>
#include <functional>
#include <string>
#include <vector>

#include "enactive/commands.hpp"

namespace cubsim::enactive {

inline constexpr int kFeatureCount = 7, kPbCount = 2, kHiddenUnits = 15;

struct GoalSample {
  std::string label;      // the command, for reports
  Eigen::VectorXd input;  // 7 features then 2 PBs
  Goal goal;
};

Eigen::VectorXd goal_input(const std::array<double, kFeatureCount>& features,
                           const Eigen::Vector2d& pb);
Eigen::VectorXd goal_target(Goal goal);

// Thesis Table 22: 50,000 iterations at learning rate 0.07. An iteration is one pass over the
// training set (Figure 67 plots the RMSE of the whole set per iteration), each sample one on-line
// back-propagation step, in a fresh random order.
struct GoalTraining {
  int iterations = 50000;
  double learning_rate = 0.07;
  double momentum = 0.0;
  int curve_every = 500;  // iterations between two points of the RMSE curve
};

struct GoalTrainingResult {
  std::vector<std::pair<int, double>> rmse_curve;  // (iteration, RMSE over all samples)
  double rmse = 0;
  double accuracy = 0;
};

class GoalNetwork {
 public:
  explicit GoalNetwork(nn::Rng& rng);
  // Throws std::invalid_argument when the network is not 9-15-4.
  explicit GoalNetwork(nn::Mlp mlp);

  Eigen::VectorXd activations(const Eigen::VectorXd& input) const { return mlp_.forward(input); }
  Goal select(const Eigen::VectorXd& input) const;

  // `progress(iteration)` is called every curve point (for a terminal progress line).
  GoalTrainingResult train(const std::vector<GoalSample>& samples, const GoalTraining& settings,
                           nn::Rng& rng, const std::function<void(int)>& progress = {});
  // Root mean squared error over every output of every sample.
  double rmse(const std::vector<GoalSample>& samples) const;
  double accuracy(const std::vector<GoalSample>& samples) const;

  const nn::Mlp& mlp() const { return mlp_; }

 private:
  nn::Mlp mlp_;
};

}  // namespace cubsim::enactive

#endif  // CUBSIM_ENACTIVE_GOAL_NETWORK_HPP
