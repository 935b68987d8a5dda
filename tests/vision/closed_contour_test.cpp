// The closed-contour rule: an outline is closed when every break of the edge curve along it has
// both ends inside one 5 x 5 square.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "edge_segmentation.hpp"

namespace {

struct Scene {
  std::vector<cv::Point> outline;
  cv::Mat1b edges;
};

// A filled square's outline, and an edge map that traces it except for a gap of `gap` pixels.
Scene square_with_gap(int gap) {
  cv::Mat1b blob(60, 60, uint8_t{0});
  cv::rectangle(blob, cv::Rect(15, 15, 30, 30), 255, cv::FILLED);
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(blob, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Scene s{outlines.at(0), cv::Mat1b(60, 60, uint8_t{0})};
  cv::rectangle(s.edges, cv::Rect(15, 15, 30, 30), 255, 1);
  if (gap > 0) s.edges(cv::Rect(25, 13, gap, 5)).setTo(0);  // cut the top side
  return s;
}

TEST(ClosedContour, UnbrokenOutlineIsClosed) {
  const Scene s = square_with_gap(0);
  const auto check = vision::check_closed(s.outline, s.edges, {});
  EXPECT_TRUE(check.closed);
  EXPECT_DOUBLE_EQ(check.edge_support, 1.0);
}

TEST(ClosedContour, SmallBreakIsBridgedWideBreakIsOpen) {
  const Scene small = square_with_gap(2);
  EXPECT_TRUE(vision::check_closed(small.outline, small.edges, {}).closed);
  const Scene wide = square_with_gap(9);
  const auto check = vision::check_closed(wide.outline, wide.edges, {});
  EXPECT_FALSE(check.closed);
  // Edge pixels count within one pixel, so the ends are gap - 1 apart.
  EXPECT_GE(check.widest_break, 8);
}

TEST(ClosedContour, NoEdgesMeansNotClosed) {
  Scene s = square_with_gap(0);
  s.edges.setTo(0);
  EXPECT_FALSE(vision::check_closed(s.outline, s.edges, {}).closed);
}

}  // namespace
