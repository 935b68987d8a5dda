// Depth from binocular disparity object by object: blobs of one colour matched across the eyes
// and triangulated from the camera poses; the wrong pairing of two same-coloured objects loses.
#include "stereo_match.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// Two eyes 68 mm apart at the origin's height, verged by `vergence` radians on a point ahead.
vision::PinholeCamera eye(double y, double yaw) {
  vision::PinholeCamera c;
  c.fx = c.fy = 257.34, c.cx = 160, c.cy = 120, c.size = {320, 240};
  // Optical frame (x right, y down, z forward) looking along world +x, turned by yaw about z.
  const cv::Matx33d look(0, 0, 1, -1, 0, 0, 0, -1, 0);
  const cv::Matx33d turn(std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0,
                         1);
  c.camera_to_world.rotation = turn * look;
  c.camera_to_world.translation = {0, y, 0};
  return c;
}

vision::FoundObject blob_at(const vision::PinholeCamera& c, const cv::Vec3d& world, int colour) {
  const cv::Vec3d p = c.camera_to_world.inverse().apply(world);
  vision::FoundObject f;
  f.colour = colour;
  f.area = 300;
  f.centroid = {c.fx * p[0] / p[2] + c.cx, c.fy * p[1] / p[2] + c.cy};
  return f;
}

TEST(StereoMatch, TriangulatesTheCentreOfEachObject) {
  const auto left = eye(0.034, -0.05), right = eye(-0.034, 0.05);
  const cv::Vec3d a(0.45, 0.05, -0.3), b(0.3, -0.08, -0.25);
  std::vector<vision::FoundObject> l{blob_at(left, a, 0), blob_at(left, b, 0)};
  const std::vector<vision::FoundObject> r{blob_at(right, b, 0), blob_at(right, a, 0)};
  vision::triangulate_objects(l, r, left, right, {});
  EXPECT_LT(cv::norm(l[0].world - a), 1e-6);
  EXPECT_LT(cv::norm(l[1].world - b), 1e-6);
  EXPECT_GT(l[0].disparity, 0);
  EXPECT_NEAR(l[0].depth, left.camera_to_world.inverse().apply(a)[2], 1e-6);
}

TEST(StereoMatch, NoBlobOfTheColourMeansNoDepth) {
  const auto left = eye(0.034, 0), right = eye(-0.034, 0);
  const cv::Vec3d a(0.4, 0, -0.2);
  std::vector<vision::FoundObject> l{blob_at(left, a, 0)};
  vision::triangulate_objects(l, {blob_at(right, a, 1)}, left, right, {});
  EXPECT_LT(l[0].disparity, 0);
}

TEST(StereoMatch, ClosestApproachOfSkewRays) {
  const auto m = vision::closest_approach({0, 0, 0}, {1, 0, 0}, {0, 1, 1}, {0, -1, 0});
  EXPECT_NEAR(m.gap, 1.0, 1e-12);
  EXPECT_NEAR(m.midpoint[2], 0.5, 1e-12);
}

}  // namespace
