// The grasp's stop rule: a finger jittering on a held object has stopped, a finger still closing
// slowly has not, and window 0 keeps the instantaneous speed rule.
#include "grasping/finger_stop_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kTick = 0.01;  // the enactive worlds run grasping at 100 Hz
constexpr double kStoppedSpeed = 5;

// Drives the rule with one finger motor (and a still second one) at position(tick), reporting
// the speed the arm state would; returns the first time it counts as stopped, or -1.
double first_stop(grasping::FingerStopRule& rule, const std::function<double(int)>& position,
                  double duration) {
  for (int tick = 0; tick * kTick <= duration; ++tick) {
    const double speed = std::abs(position(tick + 1) - position(tick)) / kTick;
    if (rule.stopped(tick * kTick, {position(tick), 40.0}, speed)) return tick * kTick;
  }
  return -1;
}

// Pressing on an object at 60 iterations: back and forth at 7 deg/s, turning every 3 ticks, so
// never slower than stopped_speed yet with no net motion (0.21 deg peak to peak).
double jitter(int tick) {
  const int phase = tick % 6;
  return 60 + 7 * kTick * (phase <= 3 ? phase : 6 - phase);
}

double closing_at(double speed_deg_s, int tick) {
  return 10 + speed_deg_s * tick * kTick;
}

TEST(FingerStopRule, AJitteringFingerCountsAsStoppedWithAWindow) {
  grasping::FingerStopRule rule(kStoppedSpeed, 0.2);
  const double stop = first_stop(rule, jitter, 3);
  EXPECT_GE(stop, 0.2 - 1e-9);  // not before the window has filled
  EXPECT_LT(stop, 0.25);
}

TEST(FingerStopRule, TheInstantaneousRuleNeverSeesTheJitterStop) {
  grasping::FingerStopRule rule(kStoppedSpeed, 0);
  EXPECT_EQ(first_stop(rule, jitter, 3), -1);
}

TEST(FingerStopRule, ASlowlyClosingFingerHasNotStopped) {
  // 6 deg/s: slower than the jitter's peaks, yet 1.2 deg net per 0.2 s window against 1 allowed.
  grasping::FingerStopRule rule(kStoppedSpeed, 0.2);
  EXPECT_EQ(first_stop(
                rule, [](int tick) { return closing_at(6, tick); }, 3),
            -1);
}

TEST(FingerStopRule, AFingerClosingBelowTheStoppedSpeedHasStopped) {
  grasping::FingerStopRule rule(kStoppedSpeed, 0.2);
  EXPECT_GE(first_stop(
                rule, [](int tick) { return closing_at(3, tick); }, 3),
            0.2 - 1e-9);
}

TEST(FingerStopRule, WindowZeroIsTheInstantaneousSpeedRule) {
  grasping::FingerStopRule rule(kStoppedSpeed, 0);
  // Positions do not matter, only this tick's speed against stopped_speed.
  EXPECT_TRUE(rule.stopped(0, {0, 0}, 4.99));
  EXPECT_FALSE(rule.stopped(0.01, {90, 0}, 5.0));
  EXPECT_TRUE(rule.stopped(0.02, {0, 180}, 0));
  EXPECT_FALSE(rule.stopped(0.03, {0, 180}, 7));
}

TEST(FingerStopRule, ARestartForgetsTheMotionBeforeIt) {
  grasping::FingerStopRule rule(kStoppedSpeed, 0.2);
  for (int tick = 0; tick <= 30; ++tick) rule.stopped(tick * kTick, {50, 0}, 0);
  ASSERT_TRUE(rule.stopped(0.31, {50, 0}, 0));
  rule.restart();
  // The fingers hold still again, but a new window must fill before they count as stopped.
  EXPECT_FALSE(rule.stopped(0.32, {50, 0}, 0));
  EXPECT_FALSE(rule.stopped(0.45, {50, 0}, 0));
  EXPECT_TRUE(rule.stopped(0.52, {50, 0}, 0));
}

TEST(FingerStopRule, BadSettingsAreRefusedByName) {
  for (double window : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      grasping::FingerStopRule rule(kStoppedSpeed, window);
      ADD_FAILURE() << "window " << window << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'stopped_window'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(grasping::FingerStopRule(0, 0.2), std::invalid_argument);
  EXPECT_THROW(grasping::FingerStopRule(-1, 0), std::invalid_argument);
}

}  // namespace
