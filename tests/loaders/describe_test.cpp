#include "describe.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "test_paths.hpp"

namespace cubsim::host {
namespace {

using test::data_file;

nlohmann::json describe_as_json(const char* file) {
  std::ostringstream out;
  EXPECT_EQ(describe_robot(data_file(file), true, out), 0);
  return nlohmann::json::parse(out.str());
}

TEST(Describe, JsonHasTheCountsMassAndParts) {
  const nlohmann::json arm = describe_as_json("two_link_arm.urdf");
  EXPECT_EQ(arm["robot"], "arm");
  EXPECT_EQ(arm["links"], 4);
  EXPECT_EQ(arm["joints"], 3);
  EXPECT_EQ(arm["controllable_joints"], 2);
  EXPECT_DOUBLE_EQ(arm["total_mass_kg"].get<double>(), 3.5);
  EXPECT_EQ(arm["parts"]["arm"], (nlohmann::json{"shoulder_pitch", "elbow_roll"}));
  ASSERT_EQ(arm["joint_list"].size(), 3u);
  EXPECT_EQ(arm["joint_list"][0]["name"], "shoulder");
  EXPECT_EQ(arm["joint_list"][0]["type"], "revolute");
  EXPECT_DOUBLE_EQ(arm["joint_list"][0]["lower"].get<double>(), -1.5);
  EXPECT_TRUE(arm["joint_list"][1]["upper"].is_null()) << "continuous";
  EXPECT_EQ(arm["sensors"][0]["name"], "tip_touch");
}

TEST(Describe, PartsIsAnEmptyObjectWithoutAPartMap) {
  const nlohmann::json robot = describe_as_json("r2d2_style.urdf");
  EXPECT_TRUE(robot["parts"].is_object());
  EXPECT_TRUE(robot["parts"].empty());
  EXPECT_EQ(robot["controllable_joints"], 2);
  EXPECT_DOUBLE_EQ(robot["total_mass_kg"].get<double>(), 22.05);
}

TEST(Describe, TextNamesJointsAndParts) {
  std::ostringstream out;
  EXPECT_EQ(describe_robot(data_file("eyes.urdf"), false, out), 0);
  const std::string text = out.str();
  EXPECT_NE(text.find("robot eyes"), std::string::npos) << text;
  EXPECT_NE(text.find("l_eye_yaw"), std::string::npos) << text;
  EXPECT_NE(text.find("part head: eyes_version"), std::string::npos) << text;
}

TEST(Describe, BrokenFileThrows) {
  std::ostringstream out;
  EXPECT_THROW(describe_robot(test::loaders_dir() / "broken" / "duplicate_link.urdf", true, out),
               LoadError);
}

}  // namespace
}  // namespace cubsim::host
