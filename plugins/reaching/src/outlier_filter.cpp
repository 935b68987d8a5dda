#include "reaching/outlier_filter.hpp"

#include <algorithm>
#include <cubsim/nn/mlp.hpp>
#include <numeric>
#include <random>
#include <stdexcept>

#include "reaching/training.hpp"

namespace reaching {

namespace {

// Distances (m) between each sample's seen hand point and the forward model's prediction,
// the model fitted to the samples marked in `use`.
std::vector<double> forward_residuals(const std::vector<BabbleSample>& samples,
                                      const std::vector<bool>& use, const Range& joint_limits,
                                      const Range& workspace,
                                      const OutlierFilterSettings& settings) {
  cubsim::nn::Rng rng(settings.seed);
  cubsim::nn::Mlp net({static_cast<int>(joint_limits.low.size()), settings.hidden, 3},
                      cubsim::nn::Activation::Sigmoid, cubsim::nn::Activation::Sigmoid, rng);
  std::vector<Eigen::VectorXd> inputs, targets;
  for (const BabbleSample& s : samples) {
    inputs.push_back(joint_limits.normalise(s.joints));
    targets.push_back(workspace.normalise(s.measured));
  }
  std::vector<size_t> order;
  for (size_t i = 0; i < samples.size(); ++i)
    if (use[i]) order.push_back(i);
  for (long epoch = 0; epoch < settings.epochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t i : order) net.train(inputs[i], targets[i], settings.learning_rate, 0.0);
  }
  std::vector<double> residuals;
  for (size_t i = 0; i < samples.size(); ++i)
    residuals.push_back(
        (workspace.denormalise(net.forward(inputs[i])) - samples[i].measured).norm());
  return residuals;
}

double median_of(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2),
                   values.end());
  return values[values.size() / 2];
}

}  // namespace

OutlierFilterResult reject_inconsistent(const std::vector<BabbleSample>& samples,
                                        const Range& joint_limits,
                                        const OutlierFilterSettings& settings) {
  if (samples.size() < 20)
    throw std::invalid_argument("rejecting outliers needs at least 20 samples, got " +
                                std::to_string(samples.size()));
  if (!(settings.max_residual_ratio > 1) || settings.rounds < 1 || settings.epochs < 1 ||
      settings.hidden < 1 || !(settings.learning_rate > 0))
    throw std::invalid_argument(
        "outlier filter needs max_residual_ratio > 1 and positive rounds, epochs, hidden units "
        "and learning rate");
  const Range workspace = workspace_of(samples);
  std::vector<bool> keep(samples.size(), true);
  OutlierFilterResult result;
  for (int round = 0; round < settings.rounds; ++round) {
    const std::vector<double> residuals =
        forward_residuals(samples, keep, joint_limits, workspace, settings);
    std::vector<double> kept_residuals;
    for (size_t i = 0; i < samples.size(); ++i)
      if (keep[i]) kept_residuals.push_back(residuals[i]);
    const double limit = settings.max_residual_ratio * median_of(kept_residuals);
    for (size_t i = 0; i < samples.size(); ++i) keep[i] = residuals[i] <= limit;
    result.median_residual_m = median_of(kept_residuals);
  }
  for (size_t i = 0; i < samples.size(); ++i)
    if (keep[i]) result.kept.push_back(samples[i]);
  result.rejected = samples.size() - result.kept.size();
  return result;
}

}  // namespace reaching
