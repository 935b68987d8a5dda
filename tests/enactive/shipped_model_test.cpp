// The shipped goal selection model against the shipped speech model's learned PBs and the
// recorded vision features: every one of the 28 commands must give its goal (issue goal: 1.0).
#include <gtest/gtest.h>

#include <cubsim/nn/model_file.hpp>

#include "enactive/goal_training_data.hpp"
#include "speech/speech_model.hpp"

using namespace cubsim::enactive;

TEST(ShippedGoalSelection, GivesTheGoalOfEachOfThe28Commands) {
  const std::string root = SOURCE_DIR;
  const auto speech = cubsim::nn::load_model<cubsim::speech::SpeechModel>(
      root + "/models/enactive_commands.speech-model");
  std::map<std::string, Eigen::Vector2d> pbs;
  for (size_t i = 0; i < speech.labels().size(); ++i)
    pbs[speech.labels()[i]] = speech.word_pbs()[i];
  const auto frames =
      read_recorded_objects(root + "/plugins/goal_selection/data/enactive_vision_objects.csv");
  const auto views = object_views(frames, {"red", "yellow", "green", "blue", "magenta"}, 1);
  const GoalNetwork net(
      cubsim::nn::load_model<cubsim::nn::Mlp>(root + "/models/goal_selection.model"));
  const auto samples = goal_samples(pbs, views);
  int wrong = 0;
  for (const GoalSample& s : samples)
    if (net.select(s.input) != s.goal) ++wrong, ADD_FAILURE() << s.label;
  EXPECT_EQ(wrong, 0) << "of " << samples.size() << " views";
  EXPECT_LT(net.rmse(samples), 0.0368);  // the thesis's training RMSE (Table 22)
}
