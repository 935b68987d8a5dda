// The grasping network and its A_R-P trainer, away from the simulator.
#include "grasping/grasp_policy.hpp"

#include <gtest/gtest.h>

#include <cubsim/nn/model_file.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "grasping/hand_layout.hpp"

namespace {

using grasping::GraspPolicy;
using grasping::LearningSettings;

// A stand-in for the hand: the reward is high when the final posture is near a target grasp
// and a finger sensor fires once the fingers pass 0.5 (so the network's touch input matters).
struct ToyHand {
  Eigen::VectorXd target =
      (Eigen::VectorXd(8) << 0.9, 0.4, 0.5, 0.9, 0.8, 0.9, 0.8, 0.7).finished();

  double attempt(GraspPolicy& policy, bool exploring, cubsim::nn::Rng& rng,
                 const LearningSettings& settings = {}) const {
    policy.begin_attempt();
    Eigen::VectorXd touch = Eigen::VectorXd::Zero(6);
    Eigen::VectorXd posture;
    for (int step = 0; step < 4; ++step) {
      posture = policy.act(touch, exploring, policy.exploration(settings), rng);
      touch[2] = posture[3] > 0.5 ? 1 : 0;  // index
      touch[1] = posture[1] > 0.3 ? 1 : 0;  // thumb
    }
    const double error = (posture - target).cwiseAbs().mean();
    return std::max(0.0, 1.0 - 2.0 * error);
  }
};

// A stand-in closer to the real hand: the object stays (reward 1) only when the closure lands in
// a holding region (thumb opposed, fingers closed, thumb not pressed flat); anything else slips
// out after a few ticks (reward 0.02).
struct ToyHoldingHand {
  static bool holds(const Eigen::VectorXd& p) {
    return p[0] > 0.55 && p[1] < 0.6 && p[3] > 0.55 && p[5] > 0.55 && p[7] > 0.5;
  }
  double attempt(GraspPolicy& policy, bool exploring, cubsim::nn::Rng& rng,
                 const LearningSettings& settings = {}) const {
    policy.begin_attempt();
    Eigen::VectorXd touch = Eigen::VectorXd::Zero(6);
    Eigen::VectorXd posture;
    for (int step = 0; step < 4 && touch.tail(5).sum() == 0; ++step) {
      posture = policy.act(touch, exploring, policy.exploration(settings), rng);
      touch[2] = posture[3] > 0.6 ? 1 : 0;  // the index meets the object
    }
    return holds(posture) ? 1.0 : 0.02;
  }
};

double mean_greedy_reward(GraspPolicy& policy, const ToyHand& hand, cubsim::nn::Rng& rng) {
  return hand.attempt(policy, false, rng);
}

TEST(GraspPolicy, HasTheThesisArchitecture) {
  cubsim::nn::Rng rng(1);
  GraspPolicy policy(rng);
  EXPECT_EQ(policy.network().input_size(), 6);
  EXPECT_EQ(policy.network().output_size(), 8);
  EXPECT_EQ(policy.network().core().layer_sizes(), (std::vector<int>{14, 5, 8}));
  EXPECT_EQ(policy.attempts_trained(), 0);
}

TEST(GraspPolicy, RewardPenaltyLearningRaisesTheRewardFromRewardAlone) {
  cubsim::nn::Rng rng(7);
  GraspPolicy policy(rng);
  ToyHand hand;
  const double before = mean_greedy_reward(policy, hand, rng);
  LearningSettings settings;
  for (int attempt = 0; attempt < 300; ++attempt) {
    const double reward = hand.attempt(policy, true, rng, settings);
    ASSERT_TRUE(policy.learn(reward, settings));
  }
  const double after = mean_greedy_reward(policy, hand, rng);
  EXPECT_EQ(policy.attempts_trained(), 300);
  EXPECT_GT(after, before + 0.2) << "before " << before << " after " << after;
  std::cout << "toy reward before " << before << " after " << after << "\n";
  EXPECT_GT(after, 0.75);
}

// The fraction of seeds for which 50 attempts, one reward each (the real experiment's budget),
// leave a network whose greedy closure holds the toy object.
double seeds_that_learn_to_hold(const LearningSettings& settings, int seeds) {
  int learnt = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    cubsim::nn::Rng rng(static_cast<uint64_t>(seed));
    GraspPolicy policy(rng);
    ToyHoldingHand hand;
    for (int attempt = 0; attempt < 50; ++attempt)
      policy.learn(hand.attempt(policy, true, rng, settings), settings);
    if (hand.attempt(policy, false, rng, settings) >= 1.0) ++learnt;
  }
  return static_cast<double>(learnt) / seeds;
}

// Several A_R-P passes per attempt find and keep a holding closure from reward alone far more
// often than one larger step (the former rule: learning rate 4, lambda 0.1, sd 0.2).
TEST(GraspPolicy, SeveralPassesFindAHoldingClosureWithinFiftyAttempts) {
  const LearningSettings settings;
  LearningSettings one_step;
  one_step.learning_rate = 4.0;
  one_step.penalty_factor = 0.1;
  one_step.exploration = 0.2;
  one_step.passes = 1;
  const double passes = seeds_that_learn_to_hold(settings, 60);
  const double single = seeds_that_learn_to_hold(one_step, 60);
  std::cout << "toy hand held after 50 attempts: " << passes << " of seeds with " << settings.passes
            << " passes, " << single << " with one step\n";
  EXPECT_GE(passes, 0.4);
  EXPECT_GT(passes, single + 0.1);
}

TEST(GraspPolicy, APartialHoldBelowTheFloorIsNoSuccess) {
  cubsim::nn::Rng rng(9);
  GraspPolicy policy(rng);
  const LearningSettings settings;
  EXPECT_TRUE(policy.is_success(1.0, settings));
  EXPECT_FALSE(policy.is_success(settings.success_reward / 2, settings));
  EXPECT_TRUE(policy.is_success(settings.success_reward + 0.05, settings));
}

TEST(GraspPolicy, NothingToLearnWithoutAnExploringAttempt) {
  cubsim::nn::Rng rng(2);
  GraspPolicy policy(rng);
  policy.begin_attempt();
  policy.act(Eigen::VectorXd::Zero(6), false, 0.15, rng);
  EXPECT_FALSE(policy.learn(1.0, {}));
  EXPECT_EQ(policy.attempts_trained(), 0);
}

TEST(GraspPolicy, RefusesBadRewardsAndInputs) {
  cubsim::nn::Rng rng(3);
  GraspPolicy policy(rng);
  EXPECT_THROW(policy.act(Eigen::VectorXd::Zero(5), true, 0.15, rng), std::invalid_argument);
  policy.begin_attempt();
  policy.act(Eigen::VectorXd::Zero(6), true, 0.15, rng);
  EXPECT_THROW(policy.learn(1.5, {}), std::invalid_argument);
}

TEST(GraspPolicy, ModelFileRoundTripKeepsOutputsAndAttempts) {
  cubsim::nn::Rng rng(4);
  GraspPolicy policy(rng);
  ToyHand hand;
  for (int i = 0; i < 5; ++i) policy.learn(hand.attempt(policy, true, rng), {});
  const auto file = std::filesystem::temp_directory_path() / "grasp_policy_test.model";
  cubsim::nn::save_model(file, policy);
  GraspPolicy loaded = cubsim::nn::load_model<GraspPolicy>(file);
  EXPECT_EQ(loaded.attempts_trained(), 5);
  policy.begin_attempt();
  loaded.begin_attempt();
  const Eigen::VectorXd touch = (Eigen::VectorXd(6) << 1, 0, 1, 0, 0, 1).finished();
  EXPECT_TRUE(policy.act(touch, false, 0.1, rng).isApprox(loaded.act(touch, false, 0.1, rng)));
  std::filesystem::remove(file);
}

TEST(GraspPolicy, RefusesAModelFileOfAnotherKindOrTruncated) {
  cubsim::nn::Rng rng(5);
  const auto file = std::filesystem::temp_directory_path() / "grasp_policy_other.model";
  cubsim::nn::save_model(file, cubsim::nn::Mlp({14, 5, 8}, cubsim::nn::Activation::Sigmoid,
                                               cubsim::nn::Activation::Sigmoid, rng));
  EXPECT_THROW(cubsim::nn::load_model<GraspPolicy>(file), cubsim::nn::ModelFileError);
  cubsim::nn::save_model(file, GraspPolicy(rng));
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 9);
  EXPECT_THROW(cubsim::nn::load_model<GraspPolicy>(file), cubsim::nn::ModelFileError);
  std::filesystem::remove(file);
}

TEST(HandLayout, MapsTable16AndTheSensors) {
  const auto motors = grasping::finger_motor_names("right");
  ASSERT_EQ(motors.size(), 8u);
  EXPECT_EQ(motors.front(), "r_thumb_oppose");
  EXPECT_EQ(motors.back(), "r_pinky");
  EXPECT_EQ(grasping::sensor_names("left")[1], "left_thumb");
  EXPECT_DOUBLE_EQ(grasping::to_degrees(0, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(grasping::to_degrees(7, 1.0), 270.0);
  EXPECT_DOUBLE_EQ(grasping::to_degrees(3, 2.0), 90.0);  // clamped
  EXPECT_NEAR(grasping::to_normalised(4, 90.0), 0.5, 1e-12);
  EXPECT_THROW(grasping::checked_hand("middle"), std::invalid_argument);
}

}  // namespace
