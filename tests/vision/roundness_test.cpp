// Roundness 4 pi A / P^2 of drawn shapes: discs near 1, squares near pi/4, long bars far below.
#include "roundness.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace {

std::vector<cv::Point> outline_of(const cv::Mat1b& picture) {
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(picture, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  return outlines.at(0);
}

TEST(Roundness, DiscsAreRoundSquaresAreNot) {
  for (int radius : {6, 10, 20}) {
    cv::Mat1b disc(80, 80, uint8_t{0});
    cv::circle(disc, {40, 40}, radius, 255, cv::FILLED);
    EXPECT_GT(vision::roundness(outline_of(disc)), 0.9) << "radius " << radius;
  }
  for (double angle : {0.0, 20.0, 45.0}) {
    cv::Mat1b square(80, 80, uint8_t{0});
    cv::Point2f corners[4];
    cv::RotatedRect({40, 40}, {24, 24}, static_cast<float>(angle)).points(corners);
    std::vector<cv::Point> polygon(corners, corners + 4);
    cv::fillConvexPoly(square, polygon, 255);
    const double r = vision::roundness(outline_of(square));
    EXPECT_NEAR(r, 3.14159 / 4, 0.06) << "angle " << angle;
  }
}

TEST(Roundness, LongBarsAreFarFromRound) {
  cv::Mat1b bar(80, 80, uint8_t{0});
  cv::rectangle(bar, cv::Rect(10, 35, 60, 8), 255, cv::FILLED);
  EXPECT_LT(vision::roundness(outline_of(bar)), 0.5);
}

}  // namespace
