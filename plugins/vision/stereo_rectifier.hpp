// Rectifies a stereo pair whose cameras may be verged: from the two cameras' world poses and
// intrinsics it computes (with OpenCV's stereoRectify) the rotations that make both image planes
// parallel and their rows epipolar lines, and remaps the images. Points found in the rectified
// left image map back to the original left camera and to the world.
#pragma once

#include <opencv2/core.hpp>

#include "pose_math.hpp"

namespace vision {

struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  RigidTransform camera_to_world;  // optical frame: x right, y down, z forward
  cv::Size size;
};

class StereoRectifier {
 public:
  // Recomputes the rectification for the current camera poses.
  void update(const PinholeCamera& left, const PinholeCamera& right);
  void rectify(const cv::Mat& left_image, const cv::Mat& right_image, cv::Mat& left_out,
               cv::Mat& right_out) const;

  // The rectified cameras share focal length f, principal point (cx, cy) and are baseline apart.
  double focal() const { return focal_; }
  double baseline() const { return baseline_; }
  cv::Point2d principal_point() const { return {cx_, cy_}; }

  // A picture of the rectified left image (one channel) resampled into the original left image.
  cv::Mat to_original_left(const cv::Mat& rectified) const;

  // A point in the rectified left camera frame, in world coordinates.
  cv::Vec3d rectified_to_world(const cv::Vec3d& p) const;
  // A rectified left pixel as a pixel of the original left image.
  cv::Point2d rectified_to_original(const cv::Point2d& pixel) const;
  // A world point as a pixel of the original left image (z <= 0: behind the camera).
  cv::Point3d world_to_original(const cv::Vec3d& world) const;

 private:
  PinholeCamera left_;
  cv::Matx33d rectify_left_ = cv::Matx33d::eye();  // original left frame -> rectified frame
  cv::Mat left_map_x_, left_map_y_, right_map_x_, right_map_y_, back_map_x_, back_map_y_;
  double focal_ = 0, baseline_ = 0, cx_ = 0, cy_ = 0;
};

}  // namespace vision
