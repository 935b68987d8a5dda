// free_substeps: the physics step in free_substeps ODE steps while no robot link touches or nears
// a world object, in substeps while one does (or did within free_hold). Nothing near: the run is
// that of the coarse step to the bit and follows the analytic motion; in contact: that of the
// fine step.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "lever.hpp"
#include "pendulum.hpp"
#include "refusal.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

using Params = std::initializer_list<std::pair<const std::string, std::string>>;

double reported(const PhysicsHarness& harness, const std::string& key) {
  const auto it = harness.reports().find(key);
  if (it == harness.reports().end()) throw std::runtime_error("no report '" + key + "'");
  return std::stod(it->second);
}

struct Fall {
  Pose pose;
  double fine_fraction = -1;  // -1: not reported (no adaptive step)
  double ode_steps = 0;
};

Fall drop_ball(Params params, int steps) {
  SceneBuilder builder;  // no ground, no robot: nothing to touch
  const int32_t ball = builder.object("ball", sphere(0.05), at(0.3, -0.2, 10.0), 0.5);
  PhysicsHarness harness(params);
  harness.build(builder.scene());
  harness.step(steps);
  Fall fall{harness.body_pose(ball), -1, 0};
  harness.stop();
  if (harness.reports().count("fine_step_fraction"))
    fall.fine_fraction = reported(harness, "fine_step_fraction");
  fall.ode_steps = reported(harness, "ode_steps");
  return fall;
}

// A lever hinged to the world (a robot link) above a cube it falls onto, or beside it.
struct LeverRun {
  Pose lever, cube;
  double fine_fraction = -1;
};

LeverRun drop_lever(bool over_cube, Params params, int steps = 750) {
  SceneBuilder builder;
  builder.ground(true);
  const int32_t cube =
      builder.object("cube", box(0.1, 0.1, 0.1), at(over_cube ? 0.25 : 0.8, 0, 0.05), 0.2);
  const int32_t link = add_lever(builder);
  builder.joint(hinge("arm", "pivot", -1, link, {0, 0, 0.14}, {0, 1, 0}, 0));
  PhysicsHarness harness(params);
  harness.build(builder.scene());
  harness.step(steps);
  LeverRun run{harness.body_pose(link), harness.body_pose(cube), -1};
  harness.stop();
  if (harness.reports().count("fine_step_fraction"))
    run.fine_fraction = reported(harness, "fine_step_fraction");
  return run;
}

double distance(const Pose& a, const Pose& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

}  // namespace

TEST(FreeSubsteps, AFallingBodyWithNothingNearTakesTheCoarseStep) {
  // A falling object would keep the fine step (free_speed); here its speed is let be.
  const Fall adaptive = drop_ball(
      {{"step", "0.002"}, {"substeps", "2"}, {"free_substeps", "1"}, {"free_speed", "1000"}}, 500);
  const Fall coarse = drop_ball({{"step", "0.002"}}, 500);
  EXPECT_EQ(adaptive.fine_fraction, 0.0);
  EXPECT_EQ(adaptive.ode_steps, 500);
  EXPECT_EQ(adaptive.pose, coarse.pose) << "the same run as the 2 ms step, to the bit";
  // Semi-implicit Euler drops g h^2 n (n + 1) / 2 after n steps of h: 1/n = 0.2 % too far.
  EXPECT_NEAR((10.0 - adaptive.pose[2]) / (0.5 * 9.81), 1.0 + 1.0 / 500, 1e-6);
  EXPECT_EQ(drop_ball({{"step", "0.002"}, {"substeps", "2"}}, 500).fine_fraction, -1)
      << "without free_substeps nothing is planned";
}

TEST(FreeSubsteps, APendulumAloneSwingsWithTheAnalyticPeriodAtTheCoarseStep) {
  const auto period_of = [](Params params) {
    SceneBuilder builder = pendulum_scene(at(0, 0, 2.0, kPendulumStart, 1, 0, 0));
    PhysicsHarness harness(params);
    harness.build(builder.scene());
    const std::vector<double> crossings = zero_crossings(harness, 6.0);
    harness.stop();
    EXPECT_EQ(reported(harness, "fine_step_fraction"), 0.0) << "the robot touches no object";
    return 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  };
  const double measured = period_of(
      {{"step", "0.002"}, {"substeps", "2"}, {"free_substeps", "1"}, {"free_margin", "0.5"}});
  const double inertia = kPendulumMass * kPendulumLength * kPendulumLength + kPendulumOwnInertia;
  const double expected =
      2 * std::numbers::pi * std::sqrt(inertia / (kPendulumMass * 9.81 * kPendulumLength));
  EXPECT_NEAR(measured / expected, 1.0, 2e-3);
}

TEST(FreeSubsteps, ARobotLinkNearOrOnAnObjectGetsTheFineStep) {
  const Params fine = {{"step", "0.002"}, {"substeps", "2"}};
  const Params adaptive_near = {
      {"step", "0.002"}, {"substeps", "2"}, {"free_substeps", "1"}, {"free_margin", "0.05"}};
  // The lever starts 3 cm above the cube, within the 5 cm margin: every step is fine.
  const LeverRun reference = drop_lever(true, fine);
  const LeverRun near = drop_lever(true, adaptive_near);
  EXPECT_EQ(near.fine_fraction, 1.0);
  EXPECT_EQ(near.lever, reference.lever);
  EXPECT_EQ(near.cube, reference.cube);
  // Without a margin the fall is coarse until the lever lands (within 0.2 s), fine after it.
  const LeverRun on = drop_lever(true, {{"step", "0.002"},
                                        {"substeps", "2"},
                                        {"free_substeps", "1"},
                                        {"free_margin", "0"},
                                        {"free_hold", "0"}});
  EXPECT_GT(on.fine_fraction, 0.7);
  EXPECT_LT(on.fine_fraction, 1.0);
  EXPECT_LT(distance(on.lever, reference.lever), 2e-3);
  // Beside the cube the lever swings down touching only the ground: always coarse.
  const LeverRun beside = drop_lever(false, adaptive_near);
  EXPECT_EQ(beside.fine_fraction, 0.0);
  EXPECT_EQ(beside.lever, drop_lever(false, {{"step", "0.002"}}).lever);
}

TEST(FreeSubsteps, TheFineStepOutlastsAnApproachByTheHold) {
  // A ball falls past the resting pendulum's bob, 1 cm from it: within the 2 cm margin for a
  // few steps, never touching it. The fine step lasts those steps, and free_hold longer.
  const auto fine_steps = [](const char* hold) {
    SceneBuilder builder = pendulum_scene(at(0, 0, 2.0));
    builder.object("ball", sphere(0.01), at(0.03, 0, 2.0), 0.1);
    PhysicsHarness harness({{"step", "0.002"},
                            {"substeps", "2"},
                            {"free_substeps", "1"},
                            {"free_margin", "0.02"},
                            {"free_hold", hold},
                            {"free_speed", "1000"}});
    harness.build(builder.scene());
    harness.step(400);
    harness.stop();
    return reported(harness, "fine_step_fraction") * 400;
  };
  const double passing = fine_steps("0");
  EXPECT_GE(passing, 3) << "the bob and the ball's boxes come within 2 cm for about 9 steps";
  EXPECT_LE(passing, 20);
  EXPECT_NEAR(fine_steps("0.1") - passing, 0.1 / 0.002, 1.01);
}

TEST(FreeSubsteps, AnObjectMovingFasterThanFreeSpeedKeepsTheFineStep) {
  const Params adaptive = {{"step", "0.002"}, {"substeps", "2"}, {"free_substeps", "1"}};
  // Dropped from rest it passes 0.02 m/s after ceil(0.02 / (9.81 x 0.002)) = 2 coarse steps.
  const Fall falling = drop_ball(adaptive, 500);
  EXPECT_NEAR(falling.fine_fraction, 498.0 / 500.0, 1e-12);
  EXPECT_EQ(falling.ode_steps, 2 * 500 - 2);
  // A cube resting on the ground, beside a lever swinging down onto the ground: coarse
  // once the cube has settled from the 1 mm it was put above its rest (within 0.1 s).
  const LeverRun resting = drop_lever(false, adaptive);
  EXPECT_LT(resting.fine_fraction, 0.1);
}

TEST(FreeSubsteps, BadValuesAreRefusedNamingTheValue) {
  expect_configure_refused({{"substeps", "2"}, {"free_substeps", "3"}},
                           {"'free_substeps' is 3", "'substeps' (2)"});
  expect_configure_refused({{"substeps", "2"}, {"free_substeps", "0"}}, {"'free_substeps' is 0"});
  expect_configure_refused({{"substeps", "2"}, {"free_substeps", "1"}, {"free_margin", "-0.01"}},
                           {"'free_margin' is -0.01", "metres"});
  expect_configure_refused({{"substeps", "2"}, {"free_substeps", "1"}, {"free_hold", "11"}},
                           {"'free_hold' is 11", "seconds"});
  expect_configure_refused({{"substeps", "2"}, {"free_substeps", "1"}, {"free_speed", "0"}},
                           {"'free_speed' is 0", "m/s"});
  expect_configure_refused({{"substeps", "2"}, {"free_substeps", "1"}, {"auto_disable", "true"}},
                           {"'auto_disable'", "'free_substeps'"});
}

}  // namespace cubsim::test
