// The iCub under icub_control in the real cubsim executable. Each test runs one icub_probe
// scenario (tests/icub/worlds/) and checks the figures it reports.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

nlohmann::json run_scenario(const std::string& name, double seconds) {
  const auto dir = std::filesystem::path(SCRATCH_DIR) / name;
  std::filesystem::create_directories(dir);
  const auto report = dir / "report.json";
  std::filesystem::remove(report);
  const std::string command = std::string(CUBSIM_EXE) + " run " + ICUB_TEST_WORLDS_DIR + "/icub_" +
                              name + ".world.xml --duration " + std::to_string(seconds) +
                              " --report " + report.string() + " 2>&1";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  size_t n = 0;
  while (pipe && (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  const int status = pipe ? pclose(pipe) : -1;
  EXPECT_EQ(status, 0) << output;
  std::ifstream in(report);
  if (!in) {
    ADD_FAILURE() << "no report: " << output;
    return nlohmann::json::object();
  }
  const nlohmann::json json = nlohmann::json::parse(in);
  return json["metrics"]["icub_probe"];
}

TEST(IcubControl, EveryMotorReachesBothLimitsWithoutPassingThem) {
  const nlohmann::json m = run_scenario("sweep", 20);
  ASSERT_TRUE(m.contains("motors")) << m.dump();
  EXPECT_EQ(m["motors"], 53);
  EXPECT_EQ(m["within_1deg_lower"], 53)
      << "worst: " << m["worst_lower"] << " " << m["max_error_lower_deg"];
  EXPECT_EQ(m["within_1deg_upper"], 53)
      << "worst: " << m["worst_upper"] << " " << m["max_error_upper_deg"];
  EXPECT_LT(m["max_limit_violation_deg"].get<double>(), 0.25) << m["violating_joint"];
}

// Measured 0.36 deg (torso pitch) over 60 s, with the PID integral of the iCub worlds and
// position targets kept 0.2 deg inside the stops (the fingers sit at theirs at home).
TEST(IcubControl, HomePostureDriftsLessThanHalfADegreeIn60s) {
  const nlohmann::json m = run_scenario("hold", 70);
  ASSERT_TRUE(m.contains("max_drift_deg")) << m.dump();
  EXPECT_LT(m["max_drift_deg"].get<double>(), 0.5) << m["worst_motor"];
}

TEST(IcubControl, CouplingsMovePhalangesAsThePartMapSays) {
  const nlohmann::json m = run_scenario("couplings", 10);
  ASSERT_TRUE(m.contains("joints_deg")) << m.dump();
  const nlohmann::json& q = m["joints_deg"];
  // hand_finger 30 -> index +10, ring -10, little -20 (gains 1/3, -1/3, -2/3)
  EXPECT_NEAR(q["l_index_add"].get<double>(), 10, 1);
  EXPECT_NEAR(q["l_ring_add"].get<double>(), -10, 1);
  EXPECT_NEAR(q["l_little_add"].get<double>(), -20, 1);
  // index_distal 90 -> both distal phalanges 45; the proximal one stays at home (0)
  EXPECT_NEAR(q["l_index_2"].get<double>(), 45, 1);
  EXPECT_NEAR(q["l_index_3"].get<double>(), 45, 1);
  EXPECT_NEAR(q["l_index_1"].get<double>(), 0, 1);
  // pinky 135 -> the six ring and little hinges at 45
  for (const char* finger : {"ring", "little"})
    for (int k = 1; k <= 3; ++k)
      EXPECT_NEAR(q["l_" + std::string(finger) + "_" + std::to_string(k)].get<double>(), 45, 1);
  EXPECT_NEAR(q["l_thumb_3"].get<double>(), 45, 1);  // thumb_distal 90, gain 1/2
  // version 20, vergence 10: left = 20 - 5, right = 20 + 5
  EXPECT_NEAR(q["l_eye_yaw"].get<double>(), 15, 1);
  EXPECT_NEAR(q["r_eye_yaw"].get<double>(), 25, 1);
  // the right hand was not commanded
  EXPECT_NEAR(q["r_index_2"].get<double>(), 0, 1);
}

TEST(IcubControl, InertialReadsGravityInTheHeadFrame) {
  const nlohmann::json m = run_scenario("inertial", 6);
  ASSERT_TRUE(m.contains("inertial_mean")) << m.dump();
  const nlohmann::json& v = m["inertial_mean"];
  const double g = 9.81, pitch = 30 * M_PI / 180;
  // Head pitched up 30 deg (a rotation of -30 deg about the world y axis): the accelerometer's
  // reaction to gravity, seen from the head, leans towards the head's +x.
  const double expected[3] = {g * std::sin(pitch), 0, g * std::cos(pitch)};
  double error2 = 0;
  for (int i = 0; i < 3; ++i) error2 += std::pow(v[3 + i].get<double>() - expected[i], 2);
  EXPECT_LT(std::sqrt(error2), 0.01 * g) << v.dump();
  EXPECT_NEAR(v[1].get<double>(), -30, 1.0)
      << "pitch of the head frame (joints track within 1 deg)";
  EXPECT_NEAR(v[0].get<double>(), 0, 0.5);
}

// The arms start at home (icub_touch.world.xml), so nothing touches the box before the torso
// pitches forward.
TEST(IcubControl, FingertipTouchFiresOnABoxAndNotOtherwise) {
  const nlohmann::json m = run_scenario("touch", 10);
  ASSERT_TRUE(m.contains("skin_on")) << m.dump();
  const nlohmann::json& on = m["skin_on"];
  for (auto it = on.begin(); it != on.end(); ++it) {
    if (it.key().starts_with("before.") || it.key().starts_with("after.right_")) {
      EXPECT_EQ(it.value(), 0) << it.key();
    }
  }
  int fingertips = 0;
  for (const char* finger : {"thumb", "index", "middle", "ring", "little"})
    fingertips += on.value(std::string("after.left_") + finger, 0);
  EXPECT_GE(fingertips, 1) << m.dump();
}

}  // namespace
