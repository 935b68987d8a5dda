// The shipped goal selection model against the shipped speech model's learned PBs and the
// recorded vision features: every one of the 28 commands must give its goal (issue goal: 1.0);
// and against the PBs the speech model infers in voices it never heard.
#include <gtest/gtest.h>

#include <cubsim/nn/model_file.hpp>
#include <iostream>

#include "enactive/goal_training_data.hpp"
#include "enactive/heard_pbs.hpp"
#include "speech/speech_evaluation.hpp"
#include "speech/speech_model.hpp"

using namespace cubsim::enactive;

TEST(ShippedGoalSelection, GivesTheGoalOfEachOfThe28Commands) {
  const std::string root = SOURCE_DIR;
  const auto speech =
      cubsim::nn::load_model<cubsim::speech::SpeechModel>(root + "/models/commands.speech-model");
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

namespace {

ObjectViews trained_views(const std::string& root) {
  const std::vector<std::string> colours{"red", "yellow", "green", "blue", "magenta"};
  const std::string data = root + "/plugins/goal_selection/data/";
  auto views =
      object_views(read_recorded_objects(data + "enactive_vision_objects.csv"), colours, 4);
  const auto random =
      object_views(read_recorded_objects(data + "enactive_vision_objects_random.csv"), colours, 40);
  for (const auto& [name, seen] : random)
    views[name].insert(views[name].end(), seen.begin(), seen.end());
  return views;
}

}  // namespace

// The PBs the shipped speech model infers in voices no model was trained on (the enactive
// evaluation's among them), heard right, with every view of the named object: measured 1 of 801
// PBs wrong in 1 of about 180 views (accuracy 0.99997), against 2 goal errors in 73 heard-right
// episodes before goal selection learnt from heard PBs.
TEST(ShippedGoalSelection, GivesTheGoalForPbsInferredInHeldOutVoices) {
  const std::string root = SOURCE_DIR;
  const GoalNetwork net(
      cubsim::nn::load_model<cubsim::nn::Mlp>(root + "/models/goal_selection.model"));
  const auto heard = read_heard_pbs(root + "/plugins/goal_selection/data/heard_pbs_held_out.csv");
  const HeardPbCheck check = check_heard_pbs(net, heard, trained_views(root));
  EXPECT_GT(check.pbs, 700);
  EXPECT_GE(check.accuracy, 0.999);
  EXPECT_LE(check.pbs_wrong, check.pbs / 100);
  for (const std::string& w : check.wrong) std::cout << "wrong goal: " << w << '\n';
}

// Goal selection learns from the training voices' heard PBs and is checked on the held-out
// voices': no voice may be in both, nor a held-out voice among those learnt from.
TEST(ShippedGoalSelection, HeardPbsOfTrainingAndHeldOutVoicesDoNotMix) {
  const std::string data = std::string(SOURCE_DIR) + "/plugins/goal_selection/data/";
  const cubsim::speech::VoiceSplit split;
  for (const HeardPb& r : read_heard_pbs(data + "heard_pbs_training.csv"))
    ASSERT_FALSE(split.held_out(r.voice)) << r.voice;
  for (const HeardPb& r : read_heard_pbs(data + "heard_pbs_held_out.csv"))
    ASSERT_TRUE(split.held_out(r.voice)) << r.voice;
}
