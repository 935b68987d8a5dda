#include "cubsim/nn/mlp.hpp"

#include <gtest/gtest.h>

#include "gradient_check.hpp"

using namespace cubsim::nn;

TEST(Mlp, BackpropagationMatchesFiniteDifferencesForEveryActivation) {
  for (Activation hidden : {Activation::Sigmoid, Activation::Tanh}) {
    for (Activation output : {Activation::Sigmoid, Activation::Tanh, Activation::Linear}) {
      Rng rng(7);
      Mlp net({3, 5, 4, 2}, hidden, output, rng, 1.0);
      const Eigen::Vector3d x(0.3, -0.7, 0.9);
      const Eigen::Vector2d target(0.2, 0.6);
      const MlpGradients g = net.squared_error_gradient(x, target);
      const double worst = worst_relative_gradient_error(
          net.weights(), g.weights, [&] { return 0.5 * (net.forward(x) - target).squaredNorm(); });
      EXPECT_LT(worst, 1e-5) << activation_name(hidden) << " / " << activation_name(output);
    }
  }
}

TEST(Mlp, InputGradientMatchesFiniteDifferences) {
  Rng rng(3);
  Mlp net({4, 6, 3}, Activation::Tanh, Activation::Sigmoid, rng, 1.0);
  Eigen::VectorXd x(4);
  x << 0.1, 0.5, -0.4, 0.8;
  const Eigen::Vector3d target(1, 0, 0.5);
  const MlpGradients g = net.squared_error_gradient(x, target);
  std::vector<Eigen::MatrixXd> input{x};
  const double worst = worst_relative_gradient_error(
      input, {g.input}, [&] { return 0.5 * (net.forward(input[0]) - target).squaredNorm(); });
  EXPECT_LT(worst, 1e-5);
}

TEST(Mlp, LearnsXorWithMomentum) {
  Rng rng(11);
  Mlp net({2, 4, 1}, Activation::Sigmoid, Activation::Sigmoid, rng, 1.0);
  const double inputs[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  const double targets[4] = {0, 1, 1, 0};
  for (int epoch = 0; epoch < 5000; ++epoch)
    for (int p = 0; p < 4; ++p)
      net.train(Eigen::Vector2d(inputs[p][0], inputs[p][1]),
                Eigen::VectorXd::Constant(1, targets[p]), 0.5, 0.9);
  for (int p = 0; p < 4; ++p) {
    const double y = net.forward(Eigen::Vector2d(inputs[p][0], inputs[p][1]))[0];
    EXPECT_NEAR(y, targets[p], 0.1) << "pattern " << p;
  }
}

TEST(Mlp, SameSeedGivesIdenticalNetworks) {
  Rng a(42), b(42);
  const Mlp first({3, 10, 5}, Activation::Sigmoid, Activation::Linear, a);
  const Mlp second({3, 10, 5}, Activation::Sigmoid, Activation::Linear, b);
  for (size_t l = 0; l < first.weights().size(); ++l)
    EXPECT_EQ(first.weights()[l], second.weights()[l]);
}

TEST(Mlp, RefusesAnInputOfTheWrongSize) {
  Rng rng(1);
  const Mlp net({3, 2, 1}, Activation::Sigmoid, Activation::Sigmoid, rng);
  EXPECT_THROW(net.forward(Eigen::Vector2d(1, 2)), std::invalid_argument);
}
