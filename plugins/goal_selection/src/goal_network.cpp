#include "enactive/goal_network.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace cubsim::enactive {

Eigen::VectorXd goal_input(const std::array<double, kFeatureCount>& features,
                           const Eigen::Vector2d& pb) {
  Eigen::VectorXd x(kFeatureCount + kPbCount);
  for (int i = 0; i < kFeatureCount; ++i) x[i] = features[static_cast<size_t>(i)];
  x.tail<kPbCount>() = pb;
  return x;
}

Eigen::VectorXd goal_target(Goal goal) {
  Eigen::VectorXd t = Eigen::VectorXd::Zero(kGoalCount);
  t[static_cast<int>(goal)] = 1.0;
  return t;
}

GoalNetwork::GoalNetwork(nn::Rng& rng)
    : mlp_({kFeatureCount + kPbCount, kHiddenUnits, kGoalCount}, nn::Activation::Sigmoid,
           nn::Activation::Sigmoid, rng) {}

GoalNetwork::GoalNetwork(nn::Mlp mlp) : mlp_(std::move(mlp)) {
  const std::vector<int> expected{kFeatureCount + kPbCount, kHiddenUnits, kGoalCount};
  if (mlp_.layer_sizes() != expected)
    throw std::invalid_argument(
        "the goal selection model is not a 9-15-4 network (7 features + 2 PBs, 15 hidden, 4 "
        "goals); retrain it with goal_selection_train");
}

Goal GoalNetwork::select(const Eigen::VectorXd& input) const {
  Eigen::Index best = 0;
  activations(input).maxCoeff(&best);
  return static_cast<Goal>(best);
}

GoalTrainingResult GoalNetwork::train(const std::vector<GoalSample>& samples,
                                      const GoalTraining& settings, nn::Rng& rng,
                                      const std::function<void(int)>& progress) {
  if (samples.empty()) throw std::invalid_argument("goal selection: no training samples");
  GoalTrainingResult result;
  std::vector<size_t> order(samples.size());
  std::iota(order.begin(), order.end(), size_t{0});
  for (int it = 0; it < settings.iterations; ++it) {
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t i : order)
      mlp_.train(samples[i].input, goal_target(samples[i].goal), settings.learning_rate,
                 settings.momentum);
    if ((it + 1) % settings.curve_every == 0) {
      result.rmse_curve.emplace_back(it + 1, rmse(samples));
      if (progress) progress(it + 1);
    }
  }
  result.rmse = rmse(samples);
  result.accuracy = accuracy(samples);
  return result;
}

double GoalNetwork::rmse(const std::vector<GoalSample>& samples) const {
  if (samples.empty()) return 0;
  double sum = 0;
  for (const GoalSample& s : samples)
    sum += (activations(s.input) - goal_target(s.goal)).squaredNorm();
  return std::sqrt(sum / static_cast<double>(samples.size() * kGoalCount));
}

double GoalNetwork::accuracy(const std::vector<GoalSample>& samples) const {
  if (samples.empty()) return 0;
  int right = 0;
  for (const GoalSample& s : samples) right += select(s.input) == s.goal;
  return static_cast<double>(right) / static_cast<double>(samples.size());
}

}  // namespace cubsim::enactive
