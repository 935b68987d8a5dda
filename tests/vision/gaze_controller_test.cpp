// Gaze control signs and depth from vergence.
#include "gaze_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(GazeController, TurnsTowardsTheTarget) {
  const vision::GazeController gaze({});
  const std::array<double, 6> head{-20, 0, 0, 0, 0, 5};  // eyes centred in the head
  // Target right of and below the centre in both eyes, nearer than the eyes verge.
  vision::TargetAngles t{0.1, 0.05, 0.05, 0.05};
  const auto v = gaze.velocities(head, t);
  EXPECT_LT(v[4], 0);  // version turns right
  EXPECT_LT(v[3], 0);  // eyes tilt down
  EXPECT_GT(v[5], 0);  // left eye sees it further right than the right eye: verge more
  // The neck follows the eyes' offset: with the eyes tilted down it pitches down, and the eyes
  // counter-rotate by as much.
  const auto follow = gaze.velocities({-20, 0, 0, -10, 0, 5}, vision::TargetAngles{});
  EXPECT_LT(follow[0], 0);
  EXPECT_NEAR(follow[3], -follow[0], 1e-9);
}

TEST(GazeController, GoesHomeWithoutTarget) {
  vision::GazeSettings settings;
  const vision::GazeController gaze(settings);
  const auto v = gaze.velocities({0, 0, 0, 0, 0, 0}, std::nullopt);
  EXPECT_LT(v[0], 0);  // home neck pitch is down
  EXPECT_NEAR(v[2], 0, 1e-12);
}

TEST(VergenceDistance, Triangulates) {
  const double b = 0.068;
  for (double d : {0.2, 0.4, 0.8}) {
    const double vergence = 2 * std::atan(b / 2 / d);
    EXPECT_NEAR(vision::vergence_distance(vergence, 0, b), d, 1e-9);
  }
  // Off the midline: a point at 0.4 m, 20 degrees to the left.
  const double x = 0.4 * std::cos(0.349), y = 0.4 * std::sin(0.349);
  const double left = std::atan2(y - b / 2, x), right = std::atan2(y + b / 2, x);
  EXPECT_NEAR(vision::vergence_distance(right - left, (left + right) / 2, b), 0.4, 1e-9);
  EXPECT_TRUE(std::isinf(vision::vergence_distance(0, 0, b)));
}

}  // namespace
