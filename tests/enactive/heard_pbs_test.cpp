#include "enactive/heard_pbs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace cubsim::enactive;

namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("heard_pbs_test_" + name + ".csv");
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::string error_reading(const std::filesystem::path& path) {
  try {
    read_heard_pbs(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

ObjectViews two_views_each() {
  ObjectViews views;
  for (const ObjectName& name : object_names())
    views[name.text()] = {{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}, {0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1}};
  return views;
}

}  // namespace

TEST(HeardPbs, WrittenRowsReadBackTheSame) {
  const std::vector<HeardPb> rows{
      {"grasp red cube", "en-gb+m1-s160-p50", "grasp red cube", false, {0.18, 0.82}},
      {"red cube", "en-us+f2-s150-p40", "red ball", true, {0.9, 0.6}}};
  const auto path = scratch("round_trip");
  write_heard_pbs(path, rows);
  const auto back = read_heard_pbs(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].command, "grasp red cube");
  EXPECT_TRUE(back[0].acted_on());
  EXPECT_FALSE(back[1].acted_on());
  EXPECT_EQ(back[1].heard, "red ball");
  EXPECT_TRUE(back[1].pb.isApprox(rows[1].pb));
  std::filesystem::remove(path);
}

TEST(HeardPbs, BrokenFilesAreRefusedNamingFileAndLine) {
  const auto path = scratch("broken");
  EXPECT_NE(error_reading(scratch("missing")).find("goal_selection_pbs"), std::string::npos);
  write_text(path, "command,pb1\n");
  EXPECT_NE(error_reading(path).find("header must be"), std::string::npos);
  write_text(path, "command,voice,heard,rejected,pb1,pb2\n");
  EXPECT_NE(error_reading(path).find("holds no heard PBs"), std::string::npos);
  write_text(path, "command,voice,heard,rejected,pb1,pb2\nfetch the ball,v,x,0,0.1,0.2\n");
  EXPECT_NE(error_reading(path).find(":2: 'fetch the ball' is not a command"), std::string::npos);
  write_text(path, "command,voice,heard,rejected,pb1,pb2\nred cube,v,red cube,0,0.1\n");
  EXPECT_NE(error_reading(path).find(":2: a row needs 6 cells"), std::string::npos);
  write_text(path, "command,voice,heard,rejected,pb1,pb2\nred cube,v,red cube,0,0.1,abc\n");
  EXPECT_NE(error_reading(path).find(":2:"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(HeardPbs, OnlyPbsHeardRightAndAcceptedBecomeSamplesEachWithViewsInTurn) {
  const std::vector<HeardPb> rows{
      {"grasp red cube", "a", "grasp red cube", false, {0.1, 0.1}},
      {"grasp red cube", "b", "grasp red ball", false, {0.2, 0.2}},  // misheard
      {"grasp red cube", "c", "grasp red cube", true, {0.3, 0.3}},   // rejected
      {"drop red cube into basket", "d", "drop red cube into basket", false, {0.4, 0.4}}};
  const auto views = two_views_each();
  const auto samples = heard_pb_samples(rows, views, 3);
  ASSERT_EQ(samples.size(), 6u);
  EXPECT_EQ(samples[0].goal, Goal::Grasp);
  EXPECT_EQ(samples[3].goal, Goal::Drop);
  EXPECT_DOUBLE_EQ(samples[0].input[7], 0.1);
  // The red cube's two views in turn across both commands: 0 1 0, then 1 0 1.
  EXPECT_DOUBLE_EQ(samples[0].input[0], 0.1);
  EXPECT_DOUBLE_EQ(samples[1].input[0], 0.7);
  EXPECT_DOUBLE_EQ(samples[2].input[0], 0.1);
  EXPECT_DOUBLE_EQ(samples[3].input[0], 0.7);
}

TEST(HeardPbs, TheCheckCountsEveryViewAndNamesThePbsWrongInSome) {
  cubsim::nn::Rng rng(2);
  GoalNetwork untrained(rng);
  const std::vector<HeardPb> rows{{"red cube", "a", "red cube", false, {0.5, 0.5}},
                                  {"reach red cube", "b", "reach red cube", false, {0.5, 0.5}},
                                  {"grasp red cube", "c", "red cube", false, {0.5, 0.5}}};
  const auto check = check_heard_pbs(untrained, rows, two_views_each());
  EXPECT_EQ(check.pbs, 2);  // the misheard one is not acted on
  // One PB for two goals: at most one of them is right in each view.
  EXPECT_LE(check.accuracy, 0.5);
  EXPECT_GE(check.pbs_wrong, 1);
  ASSERT_EQ(check.wrong.size(), static_cast<size_t>(check.pbs_wrong));
  const bool names_a_voice = check.wrong[0].find("(a)") != std::string::npos ||
                             check.wrong[0].find("(b)") != std::string::npos;
  EXPECT_TRUE(names_a_voice) << check.wrong[0];
}
