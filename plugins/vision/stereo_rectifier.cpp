#include "stereo_rectifier.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace vision {

namespace {
cv::Matx33d intrinsics(const PinholeCamera& c) {
  return {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1};
}
}  // namespace

void StereoRectifier::update(const PinholeCamera& left, const PinholeCamera& right) {
  left_ = left;
  // OpenCV wants the right camera's frame from the left's: p_right = R p_left + T.
  const RigidTransform world_to_right = right.camera_to_world.inverse();
  const cv::Matx33d r = world_to_right.rotation * left.camera_to_world.rotation;
  const cv::Vec3d t = world_to_right.apply(left.camera_to_world.translation);
  cv::Mat r1, r2, p1, p2, q;
  const cv::Mat k_left(intrinsics(left)), k_right(intrinsics(right)), no_distortion;
  cv::stereoRectify(k_left, no_distortion, k_right, no_distortion, left.size, cv::Mat(r),
                    cv::Mat(t), r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, 0, left.size);
  cv::initUndistortRectifyMap(k_left, no_distortion, r1, p1, left.size, CV_16SC2, left_map_x_,
                              left_map_y_);
  cv::initUndistortRectifyMap(k_right, no_distortion, r2, p2, right.size, CV_16SC2, right_map_x_,
                              right_map_y_);
  // And back: for every original left pixel, where it lies in the rectified left image.
  cv::initUndistortRectifyMap(p1.colRange(0, 3), no_distortion, r1.t(), k_left, left.size, CV_16SC2,
                              back_map_x_, back_map_y_);
  rectify_left_ = cv::Matx33d(r1);
  focal_ = p1.at<double>(0, 0);
  cx_ = p1.at<double>(0, 2);
  cy_ = p1.at<double>(1, 2);
  baseline_ = -p2.at<double>(0, 3) / p2.at<double>(0, 0);
}

void StereoRectifier::rectify(const cv::Mat& left_image, const cv::Mat& right_image,
                              cv::Mat& left_out, cv::Mat& right_out) const {
  cv::remap(left_image, left_out, left_map_x_, left_map_y_, cv::INTER_LINEAR);
  cv::remap(right_image, right_out, right_map_x_, right_map_y_, cv::INTER_LINEAR);
}

cv::Mat StereoRectifier::to_original_left(const cv::Mat& rectified) const {
  cv::Mat out;
  cv::remap(rectified, out, back_map_x_, back_map_y_, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  return out;
}

cv::Vec3d StereoRectifier::rectified_to_world(const cv::Vec3d& p) const {
  return left_.camera_to_world.apply(rectify_left_.t() * p);
}

cv::Point2d StereoRectifier::rectified_to_original(const cv::Point2d& pixel) const {
  const cv::Vec3d ray((pixel.x - cx_) / focal_, (pixel.y - cy_) / focal_, 1.0);
  const cv::Vec3d in_left = rectify_left_.t() * ray;
  return {left_.fx * in_left[0] / in_left[2] + left_.cx,
          left_.fy * in_left[1] / in_left[2] + left_.cy};
}

cv::Point3d StereoRectifier::world_to_original(const cv::Vec3d& world) const {
  const cv::Vec3d c = left_.camera_to_world.inverse().apply(world);
  if (c[2] <= 0) return {0, 0, c[2]};
  return {left_.fx * c[0] / c[2] + left_.cx, left_.fy * c[1] / c[2] + left_.cy, c[2]};
}

}  // namespace vision
