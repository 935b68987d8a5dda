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

// The real experiment's budget: 50 attempts, one reward each. Over several seeds the rule must
// find the holding region from reward alone and keep it.
TEST(GraspPolicy, FindsAndKeepsAHoldingClosureWithinFiftyAttempts) {
  int learnt = 0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    cubsim::nn::Rng rng(static_cast<uint64_t>(seed));
    GraspPolicy policy(rng);
    ToyHoldingHand hand;
    LearningSettings settings;
    int held_late = 0;
    for (int attempt = 0; attempt < 50; ++attempt) {
      const double reward = hand.attempt(policy, true, rng, settings);
      if (attempt >= 40 && reward >= 1.0) ++held_late;
      ASSERT_TRUE(policy.learn(reward, settings));
    }
    const double greedy = hand.attempt(policy, false, rng);
    std::cout << "seed " << seed << ": held " << held_late << " of the last 10, greedy " << greedy
              << "\n";
    if (greedy >= 1.0) ++learnt;
  }
  EXPECT_GE(learnt, seeds - 2);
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
