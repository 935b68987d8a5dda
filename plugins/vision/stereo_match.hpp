// Depth from binocular disparity, object by object: each object of the left image is paired with
// the blob of its colour in the right image whose viewing ray passes closest to its own, and its
// centre is triangulated from the two cameras' poses as the midpoint of the rays' closest
// approach. A silhouette's centroid is (nearly) the projection of a convex object's centre, so
// the triangulated point is the object's centre, not a point on its surface.
#pragma once

#include <vector>

#include "object_finder.hpp"
#include "stereo_rectifier.hpp"

namespace vision {

struct MatchSettings {
  double max_ray_gap = 0.01;    // m: rays farther apart than this at their closest do not match
  double max_area_ratio = 2.0;  // the two silhouettes' areas differ at most by this factor
  double min_depth = 0.05, max_depth = 5.0;  // m
  double max_cut_gap = 0.02;  // m, for a silhouette cut by the other eye's border (rows agree less)
};

// Fills disparity, depth and world of every left object that has a match: whole blobs by their
// centroids; an object the right eye sees cut by its border by the silhouette's uncut side.
void triangulate_objects(std::vector<FoundObject>& left, const std::vector<FoundObject>& right,
                         const PinholeCamera& left_camera, const PinholeCamera& right_camera,
                         const MatchSettings& settings);

// The fallback for one left object: the right eye's blobs of its colour cut by the border; the
// silhouettes' extreme points on the uncut side triangulated, their depth given to the centre.
void triangulate_from_cut(FoundObject& left, const std::vector<FoundObject>& right,
                          const PinholeCamera& left_camera, const PinholeCamera& right_camera,
                          const MatchSettings& settings);

struct RayMeeting {
  cv::Vec3d midpoint;
  double gap = 0;                   // distance between the rays at their closest, m
  double along_a = 0, along_b = 0;  // distances along each ray to there
};

// Closest approach of two rays from origins a and b along unit directions da and db.
RayMeeting closest_approach(const cv::Vec3d& a, const cv::Vec3d& da, const cv::Vec3d& b,
                            const cv::Vec3d& db);

}  // namespace vision
