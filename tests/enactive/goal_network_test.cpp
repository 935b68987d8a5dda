#include "enactive/goal_network.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cubsim/nn/model_file.hpp>
#include <filesystem>
#include <random>

using namespace cubsim::enactive;

namespace {

// 28 commands with PBs scattered at random over the unit square (as a speech model's word PBs
// are: nothing orders them by goal), each with one view of its object: the shape of the real
// training set without the speech model.
std::vector<GoalSample> ring_samples() {
  std::vector<GoalSample> out;
  const auto& commands = all_commands();
  cubsim::nn::Rng rng(11);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (size_t i = 0; i < commands.size(); ++i) {
    const Eigen::Vector2d pb(u(rng), u(rng));
    for (double x : {0.5})
      out.push_back({commands[i].text,
                     goal_input({x, 0.5, 0.3, 0.6, 0.8, 0.7, 0.01 * (i % 7 + 1)}, pb),
                     commands[i].goal});
  }
  return out;
}

}  // namespace

TEST(GoalNetwork, Table22SettingsLearnTwentyEightSeparablePbs) {
  cubsim::nn::Rng rng(3);
  GoalNetwork net(rng);
  const auto samples = ring_samples();
  const double before = net.rmse(samples);
  GoalTraining settings;  // 50,000 iterations, learning rate 0.07
  const auto result = net.train(samples, settings, rng);
  // Arbitrary PB-to-goal pairs are harder than a speech model's (whose PBs share structure with
  // the words); measured 0.136 RMSE and 0.93 accuracy on this set.
  EXPECT_LT(result.rmse, before / 2);
  EXPECT_LT(result.rmse, 0.2);
  EXPECT_GE(result.accuracy, 0.85);
  EXPECT_EQ(result.rmse_curve.size(), 100u);
}

TEST(GoalNetwork, SavedModelReloadsIdenticallyAndWrongShapeIsRefused) {
  cubsim::nn::Rng rng(5);
  GoalNetwork net(rng);
  const auto path = std::filesystem::temp_directory_path() / "goal_network_test.model";
  cubsim::nn::save_model(path, net.mlp());
  const GoalNetwork again(cubsim::nn::load_model<cubsim::nn::Mlp>(path));
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(9, 0.3);
  EXPECT_TRUE(net.activations(x).isApprox(again.activations(x)));
  cubsim::nn::Mlp other({9, 10, 4}, cubsim::nn::Activation::Sigmoid,
                        cubsim::nn::Activation::Sigmoid, rng);
  EXPECT_THROW(GoalNetwork{other}, std::invalid_argument);
  std::filesystem::remove(path);
}
