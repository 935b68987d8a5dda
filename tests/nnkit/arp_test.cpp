#include "cubsim/nn/arp.hpp"

#include <gtest/gtest.h>

#include "cubsim/nn/mlp.hpp"

using namespace cubsim::nn;

TEST(Arp, DeltaFollowsTheRewardPenaltyRule) {
  const Eigen::Vector2d p(0.3, 0.8), y(1, 0);
  const Eigen::VectorXd rewarded = arp_binary_delta(p, y, 1.0, 0.1);
  EXPECT_NEAR(rewarded[0], -(1 - 0.3), 1e-12);  // descend: the net input rises
  EXPECT_NEAR(rewarded[1], -(0 - 0.8), 1e-12);
  const Eigen::VectorXd penalised = arp_binary_delta(p, y, 0.0, 0.1);
  EXPECT_NEAR(penalised[0], -0.1 * (1 - 1 - 0.3), 1e-12);
  EXPECT_NEAR(penalised[1], -0.1 * (1 - 0 - 0.8), 1e-12);
  EXPECT_THROW(arp_binary_delta(p, y, 1.5, 0.1), std::invalid_argument);
}

TEST(Arp, ANetworkLearnsAnAssociationFromRewardAlone) {
  // Two contexts; the rewarded action is "fire unit 0" in the first, "fire unit 1" in the second.
  Rng rng(21);
  Mlp net({2, 6, 2}, Activation::Sigmoid, Activation::Sigmoid, rng, 0.5);
  const Eigen::Vector2d contexts[2] = {{1, 0}, {0, 1}};
  const Eigen::Vector2d wanted[2] = {{1, 0}, {0, 1}};
  for (int trial = 0; trial < 6000; ++trial) {
    const int c = trial % 2;
    const MlpTrace t = net.trace(contexts[c]);
    const Eigen::VectorXd y = sample_binary(t.output(), rng);
    const double reward = y == wanted[c] ? 1.0 : 0.0;
    net.apply(net.backward(t, arp_binary_delta(t.output(), y, reward, 0.05)).weights, 0.5, 0.0);
  }
  for (int c = 0; c < 2; ++c) {
    const Eigen::VectorXd p = net.forward(contexts[c]);
    EXPECT_GT(p[c], 0.9) << "context " << c;
    EXPECT_LT(p[1 - c], 0.1) << "context " << c;
  }
}

TEST(Arp, ContinuousUnitsMoveTheirMeanTowardsRewardedActions) {
  Rng rng(8);
  Mlp net({1, 4, 1}, Activation::Sigmoid, Activation::Sigmoid, rng, 0.5);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  const double goal = 0.8;
  for (int trial = 0; trial < 4000; ++trial) {
    const MlpTrace t = net.trace(x);
    const Eigen::VectorXd y = sample_gaussian(t.output(), 0.1, rng);
    const double reward = std::abs(y[0] - goal) < std::abs(t.output()[0] - goal) ? 1.0 : 0.0;
    net.apply(net.backward(t, arp_continuous_delta(t.output(), y, 0.1, reward, 0.5)).weights, 0.2,
              0.0);
  }
  EXPECT_NEAR(net.forward(x)[0], goal, 0.05);
}
