#include "cubsim/nn/jordan.hpp"

#include <gtest/gtest.h>

#include "gradient_check.hpp"

using namespace cubsim::nn;

TEST(Jordan, StepGradientMatchesFiniteDifferences) {
  Rng rng(5);
  JordanNetwork net(3, 6, 2, 0.5, Activation::Sigmoid, Activation::Sigmoid, rng, 1.0);
  net.step(Eigen::Vector3d(0.2, 0.4, 0.9));  // a non-zero state
  net.step(Eigen::Vector3d(0.7, 0.1, 0.3));
  const Eigen::Vector3d x(0.5, 0.5, 0.1);
  const Eigen::Vector2d target(0.9, 0.1);
  const MlpGradients g = net.squared_error_gradient(x, target);
  const double worst = worst_relative_gradient_error(
      net.core().weights(), g.weights, [&] { return 0.5 * (net.peek(x) - target).squaredNorm(); });
  EXPECT_LT(worst, 1e-5);
}

TEST(Jordan, StateKeepsADecayingMemoryOfOutputs) {
  Rng rng(2);
  JordanNetwork net(1, 3, 2, 0.25, Activation::Sigmoid, Activation::Sigmoid, rng);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.5);
  const Eigen::VectorXd y1 = net.step(x);
  EXPECT_TRUE(net.state().isApprox(y1));
  const Eigen::VectorXd y2 = net.step(x);
  EXPECT_TRUE(net.state().isApprox(0.25 * y1 + y2));
  net.reset_state();
  EXPECT_EQ(net.state().norm(), 0.0);
}

TEST(Jordan, LearnsASequenceThatNeedsItsState) {
  // The same input must give 1, 0, 1, 0, ... from a cleared state: only the fed-back output
  // can tell the steps apart.
  Rng rng(9);
  JordanNetwork net(1, 6, 1, 0.0, Activation::Sigmoid, Activation::Sigmoid, rng, 1.0);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  for (int epoch = 0; epoch < 3000; ++epoch) {
    net.reset_state();
    for (int t = 0; t < 6; ++t)
      net.train_step(x, Eigen::VectorXd::Constant(1, (t + 1) % 2), 0.5, 0.5);
  }
  net.reset_state();
  for (int t = 0; t < 6; ++t) EXPECT_NEAR(net.step(x)[0], (t + 1) % 2, 0.2) << "step " << t;
}
