#include "cubsim/nn/arp.hpp"

#include <stdexcept>

#include "cubsim/nn/activation.hpp"

namespace cubsim::nn {

namespace {
void check_reward(double reward, double penalty_factor) {
  if (!(reward >= 0.0 && reward <= 1.0))
    throw std::invalid_argument("A_R-P reward must lie in [0, 1]");
  if (!(penalty_factor >= 0.0 && penalty_factor <= 1.0))
    throw std::invalid_argument("A_R-P penalty factor lambda must lie in [0, 1]");
}
}  // namespace

Eigen::VectorXd sample_binary(const Eigen::VectorXd& probability, Rng& rng) {
  Eigen::VectorXd y(probability.size());
  for (Eigen::Index u = 0; u < y.size(); ++u) y[u] = uniform01(rng) < probability[u] ? 1.0 : 0.0;
  return y;
}

Eigen::VectorXd sample_gaussian(const Eigen::VectorXd& mean, double sd, Rng& rng) {
  Eigen::VectorXd y(mean.size());
  for (Eigen::Index u = 0; u < y.size(); ++u) y[u] = mean[u] + sd * normal(rng);
  return y;
}

Eigen::VectorXd arp_binary_delta(const Eigen::VectorXd& probability, const Eigen::VectorXd& action,
                                 double reward, double penalty_factor) {
  check_reward(reward, penalty_factor);
  const auto p = probability.array();
  const auto y = action.array();
  const Eigen::ArrayXd e = reward * (y - p) + penalty_factor * (1.0 - reward) * (1.0 - y - p);
  return (-e).matrix();
}

Eigen::VectorXd arp_continuous_delta(const Eigen::VectorXd& mean, const Eigen::VectorXd& action,
                                     double sd, double reward, double penalty_factor) {
  check_reward(reward, penalty_factor);
  if (!(sd > 0)) throw std::invalid_argument("A_R-P exploration sd must be positive");
  const double sign = reward - penalty_factor * (1.0 - reward);
  const Eigen::VectorXd e = sign * (action - mean) / sd;
  // The means are sigmoid units: the net input moves through their slope.
  return (-e).cwiseProduct(activation_slope(Activation::Sigmoid, mean));
}

}  // namespace cubsim::nn
