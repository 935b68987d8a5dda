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
      if (r.colour != l.colour || r.cut) continue;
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
  for (size_t i = 0; i < left.size(); ++i)
    if (!left_taken[i]) triangulate_from_cut(left[i], right, left_camera, right_camera, settings);
}

namespace {
// The outline's point farthest along image x (side +1) or against it (-1).
cv::Point2d extreme(const std::vector<cv::Point>& outline, int side) {
  const auto it =
      std::max_element(outline.begin(), outline.end(),
                       [side](const auto& a, const auto& b) { return side * a.x < side * b.x; });
  return {static_cast<double>(it->x), static_cast<double>(it->y)};
}
}  // namespace

void triangulate_from_cut(FoundObject& left, const std::vector<FoundObject>& right,
                          const PinholeCamera& left_camera, const PinholeCamera& right_camera,
                          const MatchSettings& settings) {
  const cv::Vec3d left_eye = left_camera.camera_to_world.translation,
                  right_eye = right_camera.camera_to_world.translation;
  const RigidTransform world_to_left = left_camera.camera_to_world.inverse();
  double best_gap = settings.max_cut_gap;
  for (const FoundObject& r : right) {
    if (r.colour != left.colour || !r.cut || r.outline.empty()) continue;
    // Cut at the right eye's left border: its right-most point is whole, and so on.
    const cv::Point2d centre = r.centroid;
    const int side = centre.x < right_camera.cx ? +1 : -1;
    const RayMeeting m =
        closest_approach(left_eye, world_ray(left_camera, extreme(left.outline, side)), right_eye,
                         world_ray(right_camera, extreme(r.outline, side)));
    if (m.gap > best_gap || m.along_a < settings.min_depth || m.along_a > settings.max_depth ||
        m.along_b < settings.min_depth)
      continue;
    best_gap = m.gap;
    // That silhouette point's depth, given to the centre's own ray.
    const double depth = world_to_left.apply(m.midpoint)[2];
    const cv::Vec3d in_camera((left.centroid.x - left_camera.cx) / left_camera.fx,
                              (left.centroid.y - left_camera.cy) / left_camera.fy, 1.0);
    left.world = left_camera.camera_to_world.apply(in_camera * depth);
    left.depth = depth;
    left.disparity = left_camera.fx * cv::norm(left_eye - right_eye) / depth;
  }
}

}  // namespace vision
