#include "stereo_match.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vision {

RayMeeting closest_approach(const cv::Vec3d& a, const cv::Vec3d& da, const cv::Vec3d& b,
                            const cv::Vec3d& db) {
  const cv::Vec3d w = a - b;
  const double c = da.dot(db), d = da.dot(w), e = db.dot(w);
  const double denominator = 1 - c * c;
  RayMeeting m;
  if (denominator < 1e-12) {  // parallel rays meet at infinity
    m.gap = std::numeric_limits<double>::infinity();
    return m;
  }
  m.along_a = (c * e - d) / denominator;
  m.along_b = (e - c * d) / denominator;
  const cv::Vec3d pa = a + da * m.along_a, pb = b + db * m.along_b;
  m.midpoint = (pa + pb) * 0.5;
  m.gap = cv::norm(pa - pb);
  return m;
}

namespace {
cv::Vec3d world_ray(const PinholeCamera& camera, const cv::Point2d& pixel) {
  const cv::Vec3d in_camera((pixel.x - camera.cx) / camera.fx, (pixel.y - camera.cy) / camera.fy,
                            1.0);
  return cv::normalize(camera.camera_to_world.rotation * in_camera);
}
}  // namespace

void triangulate_objects(std::vector<FoundObject>& left, const std::vector<FoundObject>& right,
                         const PinholeCamera& left_camera, const PinholeCamera& right_camera,
                         const MatchSettings& settings) {
  const cv::Vec3d left_eye = left_camera.camera_to_world.translation,
                  right_eye = right_camera.camera_to_world.translation;
  const double baseline = cv::norm(left_eye - right_eye);
  struct Pair {
    double gap;
    size_t l, r;
    cv::Vec3d point;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < left.size(); ++i) {
    const cv::Vec3d ray = world_ray(left_camera, left[i].centroid);
    for (size_t j = 0; j < right.size(); ++j) {
      const FoundObject &l = left[i], &r = right[j];
      if (r.colour != l.colour) continue;
      const double ratio = std::max(l.area, r.area) / std::max(1e-9, std::min(l.area, r.area));
      if (ratio > settings.max_area_ratio) continue;
      const RayMeeting m =
          closest_approach(left_eye, ray, right_eye, world_ray(right_camera, r.centroid));
      if (m.gap > settings.max_ray_gap || m.along_a < settings.min_depth ||
          m.along_a > settings.max_depth || m.along_b < settings.min_depth)
        continue;
      pairs.push_back({m.gap, i, j, m.midpoint});
    }
  }
  // One-to-one, the best-agreeing pairs first: two objects of one colour cannot share a blob.
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.gap < b.gap; });
  std::vector<bool> left_taken(left.size()), right_taken(right.size());
  const RigidTransform world_to_left = left_camera.camera_to_world.inverse();
  for (const Pair& p : pairs) {
    if (left_taken[p.l] || right_taken[p.r]) continue;
    left_taken[p.l] = right_taken[p.r] = true;
    FoundObject& l = left[p.l];
    l.world = p.point;
    l.depth = world_to_left.apply(p.point)[2];
    l.disparity = left_camera.fx * baseline / l.depth;  // as after rectification: f B / Z
  }
}

}  // namespace vision
