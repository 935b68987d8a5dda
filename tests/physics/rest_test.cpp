// Objects at rest (auto_disable): a world object that has settled is no longer integrated, so
// its pose holds bit for bit where it settled, and it wakes when something moving strikes it.
#include <gtest/gtest.h>

#include <cmath>

#include "refusal.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

double moved(const Pose& a, const Pose& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

}  // namespace

TEST(Rest, ASettledObjectHoldsItsPoseExactlyWhereItSettled) {
  Pose settled_with{}, settled_without{};
  for (const char* auto_disable : {"true", "false"}) {
    SceneBuilder builder;
    builder.ground(true);
    const int32_t cube = builder.object("cube", box(0.1, 0.1, 0.1), at(0, 0, 0.2), 0.5);
    PhysicsHarness harness({{"auto_disable", auto_disable}});
    harness.build(builder.scene());
    harness.step(1000);
    const Pose settled = harness.body_pose(cube);
    harness.step(1000);
    const Pose later = harness.body_pose(cube);
    if (std::string(auto_disable) == "true") {
      settled_with = later;
      EXPECT_EQ(settled, later) << "a resting object still moves";
    } else {
      settled_without = later;
      EXPECT_NE(settled, later) << "without auto_disable the solver still integrates it";
    }
  }
  EXPECT_NEAR(settled_with[2], 0.05, 1.5e-3);  // within the 1 mm surface layer
  EXPECT_LT(moved(settled_with, settled_without), 1e-3);
}

TEST(Rest, AnObjectAtRestWakesWhenStruck) {
  // The cube moves as far as it does when it never rests (asleep, it would not move at all).
  double displacement[2] = {0, 0};
  for (const int rests : {0, 1}) {
    SceneBuilder builder;
    builder.ground(true);
    Shape slippery = box(0.1, 0.1, 0.1);
    slippery.mu = 0.05;
    const int32_t cube = builder.object("cube", slippery, at(0, 0, 0.05), 0.1);
    // Falls for 0.45 s, long after the cube has come to rest, onto its top edge: it shoves the
    // cube aside.
    const int32_t ball = builder.object("ball", sphere(0.03), at(0.068, 0, 1.1), 1.0);
    PhysicsHarness harness(
        {{"auto_disable", rests ? "true" : "false"}, {"auto_disable_time", "0.1"}});
    harness.build(builder.scene());
    harness.step(300);
    const Pose resting = harness.body_pose(cube);
    ASSERT_GT(harness.body_pose(ball)[2], 0.5) << "the ball landed before the cube came to rest";
    harness.step(1000);
    displacement[rests] = moved(resting, harness.body_pose(cube));
  }
  EXPECT_GT(displacement[0], 1e-3);
  EXPECT_NEAR(displacement[1] / displacement[0], 1.0, 0.2)
      << "struck at rest it moved " << displacement[1] << ", awake " << displacement[0];
}

TEST(Rest, BadThresholdsAreRefusedByName) {
  for (const char* name : {"auto_disable_linear", "auto_disable_angular", "auto_disable_time"})
    expect_configure_refused({{name, "0"}}, {name});
}

}  // namespace cubsim::test
