#include "enactive/commands.hpp"

#include <gtest/gtest.h>

#include <set>

#include "enactive/heard_word.hpp"
#include "enactive/seen_objects.hpp"

using namespace cubsim::enactive;

TEST(Commands, TwentyEightDistinctCommandsSevenPerGoal) {
  const auto& all = all_commands();
  ASSERT_EQ(all.size(), 28u);
  std::set<std::string> texts;
  int per_goal[kGoalCount] = {};
  for (const Command& c : all) texts.insert(c.text), ++per_goal[static_cast<int>(c.goal)];
  EXPECT_EQ(texts.size(), 28u);
  for (int g = 0; g < kGoalCount; ++g) EXPECT_EQ(per_goal[g], 7);
}

TEST(Commands, ParsesGoalAndObject) {
  const auto c = parse_command("drop blue cube into basket");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->goal, Goal::Drop);
  EXPECT_EQ(c->object.colour, "blue");
  EXPECT_EQ(c->object.shape, "cube");
  EXPECT_EQ(parse_command("teddy bear")->goal, Goal::Idle);
  EXPECT_FALSE(parse_command("drop blue cube"));
  EXPECT_FALSE(parse_command(""));
  EXPECT_THROW(goal_from_name("jump"), std::invalid_argument);
}

TEST(HeardWord, ParsesTheSpeechMessageAndRefusesOthers) {
  const HeardWord w = parse_heard_word(R"({"word": "red ball", "confidence": 0.4})");
  EXPECT_EQ(w.word, "red ball");
  EXPECT_DOUBLE_EQ(w.confidence, 0.4);
  EXPECT_TRUE(parse_heard_word(R"({"word": "", "confidence": 0})").word.empty());
  EXPECT_THROW(parse_heard_word("red ball"), std::invalid_argument);
}

namespace {
SeenObject seen(int colour, double roundness, double area, double x = 0.5) {
  SeenObject o;
  o.colour = colour, o.roundness = roundness, o.area = area, o.image_x = x;
  return o;
}
const std::vector<std::string> kColours{"red", "yellow", "green", "blue", "magenta"};
}  // namespace

TEST(SelectObject, BallIsTheRounderCubeTheLessRoundOfOneColour) {
  const std::vector<SeenObject> objects{seen(3, 0.80, 300), seen(0, 0.96, 250), seen(3, 0.92, 260)};
  EXPECT_EQ(select_object(objects, kColours, {"blue", "ball"}), 2u);
  EXPECT_EQ(select_object(objects, kColours, {"blue", "cube"}), 0u);
  EXPECT_EQ(select_object(objects, kColours, {"red", "ball"}), 1u);
  // A lone red object as round as a ball is no cube; a lone red cube-ish one is; no green at all.
  EXPECT_FALSE(select_object(objects, kColours, {"red", "cube"}));
  EXPECT_EQ(select_object({seen(0, 0.88, 250)}, kColours, {"red", "cube"}), 0u);
  EXPECT_FALSE(select_object(objects, kColours, {"green", "cube"}));
  EXPECT_FALSE(select_object(objects, kColours, {"purple", "cube"}));
}

TEST(SeenObjects, ParsesVisionMessageAndRefusesAWrongCount) {
  std::vector<double> v{2};
  for (int i = 0; i < 20; ++i) v.push_back(i);
  const auto objects = parse_seen_objects(v);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_DOUBLE_EQ(objects[1].root[0], 13);
  EXPECT_EQ(objects[1].colour, 16);
  v.pop_back();
  EXPECT_THROW(parse_seen_objects(v), std::invalid_argument);
  const auto f = attention_features(objects[0], 2);
  for (double x : f) EXPECT_TRUE(x >= 0 && x <= 1);
}
