// Template tracking by normalised cross-correlation: a single template finds its own patch; a
// scaled and rotated set finds a patch shown larger and turned, and says by how much.
#include "template_tracker.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace {

// A textured "hand": a few blobs of different greys on a mid-grey square.
cv::Mat1b hand_picture(int size) {
  cv::Mat1b p(size, size, uint8_t{110});
  cv::ellipse(p, {size / 2, size / 2}, {size / 3, size / 5}, 0, 0, 360, 220, cv::FILLED);
  cv::circle(p, {size / 4, size / 4}, size / 8, 30, cv::FILLED);
  cv::rectangle(p, cv::Rect(size / 2, size * 2 / 3, size / 3, size / 6), 180, cv::FILLED);
  return p;
}

cv::Mat1b noisy_background() {
  cv::Mat1b image(240, 320);
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, 60, 140);
  cv::GaussianBlur(image, image, {5, 5}, 1.5);
  return image;
}

TEST(TemplateTracker, SingleTemplateFindsItsPatch) {
  cv::Mat1b image = noisy_background();
  const cv::Mat1b hand = hand_picture(30);
  hand.copyTo(image(cv::Rect(200, 60, 30, 30)));
  const vision::TemplateTracker tracker(hand);
  const auto m = tracker.match(image, 0.8);
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.centre.x, 214.5, 1.0);
  EXPECT_NEAR(m.centre.y, 74.5, 1.0);
  EXPECT_GT(m.score, 0.95);
}

TEST(TemplateTracker, ScaledRotatedSetFindsTurnedLargerPatch) {
  cv::Mat1b image = noisy_background();
  const cv::Mat1b hand = hand_picture(30);
  // The hand as it appears later: 1.3 times larger and turned by 30 degrees.
  cv::Mat transform = cv::getRotationMatrix2D({19.5f, 19.5f}, 30, 1.3);
  cv::Mat1b shown(40, 40, uint8_t{110});
  cv::Mat1b padded(40, 40, uint8_t{110});
  hand.copyTo(padded(cv::Rect(5, 5, 30, 30)));
  cv::warpAffine(padded, shown, transform, shown.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 110);
  shown.copyTo(image(cv::Rect(80, 150, 40, 40)));

  const vision::TemplateTracker single(hand);
  const vision::TemplateTracker set(hand, {0.8, 1.0, 1.3}, {-30, 0, 30, 60});
  EXPECT_EQ(set.size(), 12u);
  const auto best = set.match(image, 0.8);
  ASSERT_TRUE(best.found);
  EXPECT_NEAR(best.centre.x, 99.5, 2.0);
  EXPECT_NEAR(best.centre.y, 169.5, 2.0);
  EXPECT_DOUBLE_EQ(best.scale, 1.3);
  EXPECT_DOUBLE_EQ(best.angle, 30);
  EXPECT_GT(best.score, single.match(image, 0.0).score);
}

}  // namespace
