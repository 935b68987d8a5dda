// A body in free fall follows z(t) = z0 - g t^2 / 2.
#include <gtest/gtest.h>

#include "scene_builder.hpp"

namespace cubsim::test {

TEST(FreeFall, DropAfterOneSecondMatchesHalfGTSquared) {
  SceneBuilder builder;  // no ground: nothing to touch
  const int32_t ball = builder.object("ball", sphere(0.05), at(0.3, -0.2, 10.0), 0.5);
  // Semi-implicit Euler drops g h^2 n (n + 1) / 2 after n steps of h: a relative excess of
  // 1/n, so two sub-steps of the 1 ms step keep it at 0.05 %.
  PhysicsHarness harness({{"step", "0.001"}, {"substeps", "2"}});
  harness.build(builder.scene());
  harness.step(1000);
  const Pose pose = harness.body_pose(ball);
  const double expected_drop = 0.5 * 9.81 * 1.0 * 1.0;
  EXPECT_NEAR((10.0 - pose[2]) / expected_drop, 1.0, 1e-3);
  EXPECT_DOUBLE_EQ(pose[0], 0.3);
  EXPECT_DOUBLE_EQ(pose[1], -0.2);
}

TEST(FreeFall, FullSolverFallsTheSame) {
  SceneBuilder builder;
  const int32_t ball = builder.object("ball", box(0.1, 0.2, 0.3), at(0, 0, 10.0), 2.0);
  PhysicsHarness harness({{"solver", "full"}, {"substeps", "4"}});
  harness.build(builder.scene());
  harness.step(1000);
  EXPECT_NEAR((10.0 - harness.body_pose(ball)[2]) / 4.905, 1.0, 1e-3);
}

}  // namespace cubsim::test
