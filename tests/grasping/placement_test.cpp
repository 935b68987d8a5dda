// Where the objects go under the palm: the teddy bear upright (head at the palm) and lying on
// its back across it (body at the palm), from its collision geoms.
#include "grasping/placement.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

cubsim_geom sphere(double radius, double x, double y, double z) {
  cubsim_geom g{};
  g.shape = CUBSIM_SHAPE_SPHERE;
  g.dims[0] = radius;
  g.pose[0] = x;
  g.pose[1] = y;
  g.pose[2] = z;
  g.pose[3] = 1;
  g.collides = 1;
  return g;
}

// The teddy bear of the grasping worlds: body, head, ears, arms and legs.
std::vector<cubsim_geom> teddy_geoms() {
  return {sphere(0.02, 0, 0, 0),
          sphere(0.015, 0, 0, 0.03),
          sphere(0.006, 0.011, 0, 0.042),
          sphere(0.006, -0.011, 0, 0.042),
          sphere(0.007, 0.021, 0, 0.008),
          sphere(0.006, 0.027, 0.004, 0),
          sphere(0.007, -0.021, 0, 0.008),
          sphere(0.006, -0.027, 0.004, 0),
          sphere(0.008, 0.011, 0.004, -0.02),
          sphere(0.008, -0.011, 0.004, -0.02)};
}

cubsim_body body_of(const std::vector<cubsim_geom>& geoms) {
  cubsim_body b{};
  b.geom_count = static_cast<uint32_t>(geoms.size());
  b.geoms = geoms.data();
  return b;
}

TEST(Placement, TheUprightTeddyBearReachesThePalmWithItsEars) {
  const std::vector<cubsim_geom> geoms = teddy_geoms();
  EXPECT_NEAR(grasping::top_height(body_of(geoms)), 0.048, 1e-9);
  EXPECT_NEAR(grasping::bottom_depth(body_of(geoms)), 0.028, 1e-9);
}

TEST(Placement, LyingOnItsBackTheTeddyBearsBodyTouchesThePalm) {
  const std::vector<cubsim_geom> geoms = teddy_geoms();
  const Eigen::Quaterniond turn = grasping::lying_on_back();
  // The object's direction towards the palm is its back, -y.
  const Eigen::Vector3d to_palm = turn.conjugate() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((to_palm + Eigen::Vector3d::UnitY()).norm(), 0, 1e-9);
  EXPECT_NEAR(grasping::extent_along(body_of(geoms), to_palm), 0.02, 1e-9);
  // Its head points across the palm (x of the upright placement's frame).
  EXPECT_NEAR((turn * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 0, 1e-9);
}

TEST(Placement, ALyingObjectsCentreSitsItsTopAndGapBelowThePalm) {
  const grasping::PalmFrame palm = grasping::icub_palm(true);
  const cubsim::Pose hand{0, 0, 0, 1, 0, 0, 0};
  const cubsim::Pose pose =
      grasping::pose_under_palm(hand, palm, 0.02, 0.002, {0, 0}, grasping::lying_on_back());
  const Eigen::Vector3d centre(pose[0], pose[1], pose[2]);
  EXPECT_NEAR((centre - (palm.centre + palm.normal * 0.022)).norm(), 0, 1e-9);
  // Its back (-y) faces the palm: along the palm's inward normal.
  const Eigen::Quaterniond q(pose[3], pose[4], pose[5], pose[6]);
  EXPECT_NEAR((q * -Eigen::Vector3d::UnitY() + palm.normal).norm(), 0, 1e-9);
}

}  // namespace
