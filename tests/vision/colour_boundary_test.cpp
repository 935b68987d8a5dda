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
