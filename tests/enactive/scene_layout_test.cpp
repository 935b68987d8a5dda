#include "scene_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ground_truth.hpp"

using namespace enactive_eval;

TEST(SceneLayout, SevenObjectsApartInsideTheRegionAndClearOfTheBasket) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const Region region{0.20, 0.42, -0.10, 0.12};
  for (int trial = 0; trial < 50; ++trial) {
    const auto spots =
        random_layout(7, region, 0.07, {{0.38, -0.165}}, 0.13, [&] { return u(rng); });
    ASSERT_EQ(spots.size(), 7u);
    for (size_t i = 0; i < spots.size(); ++i) {
      EXPECT_TRUE(spots[i].x >= region.x_min && spots[i].x <= region.x_max);
      EXPECT_TRUE(spots[i].y >= region.y_min && spots[i].y <= region.y_max);
      EXPECT_GE(std::hypot(spots[i].x - 0.38, spots[i].y + 0.165), 0.13);
      for (size_t j = 0; j < i; ++j)
        EXPECT_GE(std::hypot(spots[i].x - spots[j].x, spots[i].y - spots[j].y), 0.07);
    }
  }
  EXPECT_THROW(random_layout(7, {0.2, 0.25, 0, 0.05}, 0.085, {}, 0, [&] { return u(rng); }),
               std::runtime_error);
}

TEST(SceneLayout, TheFirstObjectGoesIntoTheReachRegionWithRoomAroundIt) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const Region region{0.20, 0.42, -0.10, 0.12}, reach{0.18, 0.24, -0.19, -0.09};
  for (int trial = 0; trial < 50; ++trial) {
    const auto spots = random_layout(
        7, region, 0.07, {{0.32, -0.21}}, 0.13, [&] { return u(rng); }, reach, 0.12);
    ASSERT_EQ(spots.size(), 7u);
    EXPECT_TRUE(spots[0].x >= reach.x_min && spots[0].x <= reach.x_max);
    EXPECT_TRUE(spots[0].y >= reach.y_min && spots[0].y <= reach.y_max);
    EXPECT_GE(std::hypot(spots[0].x - 0.32, spots[0].y + 0.21), 0.13);
    for (size_t i = 1; i < spots.size(); ++i) {
      EXPECT_TRUE(spots[i].x >= region.x_min && spots[i].x <= region.x_max);
      EXPECT_GE(std::hypot(spots[i].x - spots[0].x, spots[i].y - spots[0].y), 0.12);
    }
  }
}

TEST(GroundTruth, InsideTheBasketMeansWithinItsWallsAndBelowItsRim) {
  Basket b;
  b.pose = {0.30, -0.27, 0.555, 1, 0, 0, 0};
  EXPECT_TRUE(in_basket({0.31, -0.25, 0.58, 1, 0, 0, 0}, b));
  EXPECT_FALSE(in_basket({0.31, -0.17, 0.58, 1, 0, 0, 0}, b));  // beside it
  EXPECT_FALSE(in_basket({0.30, -0.27, 0.75, 1, 0, 0, 0}, b));  // held above it
}

TEST(GroundTruth, PixelsFromCentreOfAPointOnTheOpticalAxis) {
  cubsim::Image eye;
  eye.width = 320, eye.height = 240, eye.fx = eye.fy = 257, eye.cx = 160, eye.cy = 120;
  eye.pose = {0, 0, 0, 1, 0, 0, 0};  // looking along world z
  EXPECT_NEAR(pixels_from_centre(eye, {0, 0, 1}), 0, 1e-9);
  EXPECT_NEAR(pixels_from_centre(eye, {0.1, 0, 1}), 25.7, 1e-6);
  EXPECT_LT(pixels_from_centre(eye, {0, 0, -1}), 0);
}
