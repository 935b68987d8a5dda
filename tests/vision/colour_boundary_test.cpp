// A green object on the brown table has almost the table's luminance, so Canny finds no outline
// around it; the colour regions' own boundaries close it.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "object_finder.hpp"
#include "vision_pipeline.hpp"

namespace {

TEST(ColourBoundary, GreenOnBrownIsClosedByItsColourBoundary) {
  // Table (134 89 45) and green (60 130 40) have nearly the same grey level.
  cv::Mat3b picture(120, 160, cv::Vec3b(134, 89, 45));
  cv::circle(picture, {80, 60}, 15, cv::Scalar(60, 130, 40), cv::FILLED);
  cv::Mat1b grey;
  cv::cvtColor(picture, grey, cv::COLOR_RGB2GRAY);
  const auto classes = vision::default_colour_classes();
  cv::Mat1f hue;
  const cv::Mat1s labels = vision::classify_pixels(picture, classes, &hue);
  const vision::EdgeSettings edges;
  const cv::Mat1b luminance_only = vision::edge_map(grey, cv::Mat1b(), edges);
  EXPECT_TRUE(vision::find_objects(labels, hue, luminance_only, classes.size(), {}, edges).empty());
  cv::Mat1b with_colour;
  cv::bitwise_or(luminance_only, vision::label_boundaries(labels), with_colour);
  const auto found = vision::find_objects(labels, hue, with_colour, classes.size(), {}, edges);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(classes[static_cast<size_t>(found[0].colour)].name, "green");
  EXPECT_GT(found[0].roundness, 0.9);
}

}  // namespace

namespace {

// The boundaries as first defined, pixel by pixel: the reference the faster marking must equal.
cv::Mat1b reference_boundaries(const cv::Mat1s& labels) {
  cv::Mat1b out(labels.size(), uint8_t{0});
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      if (x + 1 < labels.cols && labels(y, x + 1) != labels(y, x)) out(y, x) = out(y, x + 1) = 255;
      if (y + 1 < labels.rows && labels(y + 1, x) != labels(y, x)) out(y, x) = out(y + 1, x) = 255;
    }
  return out;
}

TEST(ColourBoundary, BoundariesAreEveryPairOfNeighboursWithDifferentLabels) {
  cv::RNG random(3);
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(7, 1), cv::Size(1, 5), cv::Size(33, 17)}) {
    cv::Mat1s labels(size);
    // Mostly unlabelled with patches of classes, as a real image gives.
    for (int y = 0; y < size.height; ++y)
      for (int x = 0; x < size.width; ++x)
        labels(y, x) = static_cast<int16_t>(random.uniform(0, 3) == 0 ? random.uniform(0, 4) : -1);
    const cv::Mat1b expected = reference_boundaries(labels);
    EXPECT_EQ(cv::countNonZero(vision::label_boundaries(labels) != expected), 0) << size;
    cv::Mat1b marks(size, uint8_t{0});
    marks(0, 0) = 255;  // a mark already there stays
    vision::mark_label_boundaries(labels, marks);
    cv::Mat1b with_mark = expected.clone();
    with_mark(0, 0) = 255;
    EXPECT_EQ(cv::countNonZero(marks != with_mark), 0) << size;
  }
}

}  // namespace
