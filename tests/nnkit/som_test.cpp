#include "cubsim/nn/som.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cubsim::nn;

TEST(Som, WidthAndRateFollowTheExponentialSchedules) {
  Rng rng(1);
  SelfOrganisingMap som(1, 5, 1, {.sigma0 = 2.0, .tau1 = 100, .eta0 = 0.5, .tau2 = 50}, rng);
  for (int n = 0; n < 100; ++n) som.train(Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_NEAR(som.width(), 2.0 * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(som.learning_rate(), 0.5 * std::exp(-2.0), 1e-12);
}

TEST(Som, WinnerMovesFullyAndNeighboursByTheGaussian) {
  Rng rng(3);
  SelfOrganisingMap som(1, 3, 1, {.sigma0 = 1.0, .tau1 = 1e9, .eta0 = 1.0, .tau2 = 1e9}, rng);
  const Eigen::MatrixXd before = som.weights();
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 2.0);
  const int w = som.winner(x);
  som.train(x);
  EXPECT_NEAR(som.weights()(w, 0), 2.0, 1e-9);
  for (int j = 0; j < 3; ++j) {
    const double h = std::exp(-std::pow(j - w, 2) / 2.0);
    EXPECT_NEAR(som.weights()(j, 0), before(j, 0) + h * (2.0 - before(j, 0)), 1e-9);
  }
}

TEST(Som, OrdersAOneDimensionalInput) {
  Rng rng(17);
  SelfOrganisingMap som(1, 10, 1, {.sigma0 = 5.0, .tau1 = 1500, .eta0 = 0.3, .tau2 = 3000}, rng);
  for (int n = 0; n < 6000; ++n) som.train(Eigen::VectorXd::Constant(1, uniform01(rng)));
  // An ordered map is monotonic along the chain, in one direction or the other.
  const Eigen::VectorXd w = som.weights().col(0);
  bool increasing = true, decreasing = true;
  for (int j = 1; j < 10; ++j) increasing &= w[j] > w[j - 1], decreasing &= w[j] < w[j - 1];
  EXPECT_TRUE(increasing || decreasing) << w.transpose();
  // And it covers the input range.
  EXPECT_LT(w.minCoeff(), 0.15);
  EXPECT_GT(w.maxCoeff(), 0.85);
}
