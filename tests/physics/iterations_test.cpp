// untouched_iterations: QuickStep's full count only for islands in which a robot link touches a
// world object; the rest (a robot in free space, objects resting alone) get fewer. A lever
// hinged to the world falls onto a cube (touched); a second cube rests on its own (untouched).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "refusal.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

using Params = std::initializer_list<std::pair<const std::string, std::string>>;

struct LeverScene {
  SceneBuilder builder;
  int32_t lever = -1, pressed_cube = -1, lone_cube = -1;
};

// lever_over_cube false: the lever swings down beside the pressed cube, touching nothing.
LeverScene lever_scene(bool lever_over_cube) {
  LeverScene s;
  s.builder.ground(true);
  const double cube_x = lever_over_cube ? 0.25 : 0.6;
  s.pressed_cube = s.builder.object("pressed_cube", box(0.1, 0.1, 0.1), at(cube_x, 0, 0.05), 0.2);
  s.lone_cube = s.builder.object("lone_cube", box(0.1, 0.1, 0.1), at(0, 1, 0.05), 0.2);
  LinkSpec lever = link_at("arm", "lever", at(0, 0, 0.14), 0.5);
  lever.com = {0.15, 0, 0};
  Shape bar = box(0.3, 0.04, 0.02);
  bar.pose = at(0.15, 0, 0);
  lever.shapes = {bar};
  s.lever = s.builder.link(lever);
  s.builder.joint(hinge("arm", "pivot", -1, s.lever, {0, 0, 0.14}, {0, 1, 0}, 0));
  return s;
}

struct Outcome {
  Pose lever, pressed_cube, lone_cube;
  std::map<std::string, std::string> reports;
};

Outcome simulate(bool lever_over_cube, Params params, int steps = 1500) {
  LeverScene s = lever_scene(lever_over_cube);
  PhysicsHarness harness(params);
  harness.build(s.builder.scene());
  harness.step(steps);
  Outcome r{harness.body_pose(s.lever),
            harness.body_pose(s.pressed_cube),
            harness.body_pose(s.lone_cube),
            {}};
  harness.stop();
  r.reports = harness.reports();
  return r;
}

double distance(const Pose& a, const Pose& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

double reported(const Outcome& r, const std::string& key) {
  const auto it = r.reports.find(key);
  if (it == r.reports.end()) throw std::runtime_error("no report '" + key + "'");
  return std::stod(it->second);
}

}  // namespace

TEST(Iterations, AnUntouchedCountEqualToIterationsChangesNothing) {
  const Outcome plain = simulate(true, {{"iterations", "40"}});
  const Outcome same = simulate(true, {{"iterations", "40"}, {"untouched_iterations", "40"}});
  const Outcome logged = simulate(true, {{"iterations", "40"}, {"solver_log", "true"}});
  EXPECT_EQ(plain.lever, same.lever);
  EXPECT_EQ(plain.pressed_cube, same.pressed_cube);
  EXPECT_EQ(plain.lever, logged.lever);
  EXPECT_EQ(plain.reports.count("mean_row_iterations"), 0u) << "rows are counted only on request";
  // Counting rows reads the solver's input and changes nothing; 40 iterations everywhere.
  EXPECT_NEAR(reported(logged, "mean_row_iterations"),
              40 * (reported(logged, "mean_touched_rows") + reported(logged, "mean_robot_rows") +
                    reported(logged, "mean_objects_rows")),
              1e-6);
  const auto csv = std::filesystem::temp_directory_path() / "solver_rows.csv";
  std::ifstream lines(csv);
  int count = 0;
  for (std::string line; std::getline(lines, line);) ++count;
  EXPECT_EQ(count, 1 + 150) << csv << ": a header and a line every 10 ms of the 1.5 s";
}

TEST(Iterations, OnlyIslandsWhereARobotTouchesAnObjectCountAsTouched) {
  const Params split = {{"iterations", "80"}, {"untouched_iterations", "10"}};
  const Outcome pressing = simulate(true, split);
  const Outcome beside = simulate(false, split);
  // The lever lands on the cube within 0.2 s and stays on it.
  EXPECT_GT(reported(pressing, "touched_step_fraction"), 0.8);
  EXPECT_EQ(reported(beside, "touched_step_fraction"), 0.0);
  // The lever's hinge (5 rows, no motor); the cubes' four contacts each (3 rows), and the
  // lever's own on the ground once it has swung down.
  EXPECT_NEAR(reported(beside, "mean_joint_rows"), 5, 1e-9);
  EXPECT_GT(reported(beside, "mean_contact_rows"), 24 - 0.5);
  EXPECT_LT(reported(beside, "mean_contact_rows"), 24 + 3 * 8);
  EXPECT_LT(reported(pressing, "mean_row_iterations"),
            80 * (reported(pressing, "mean_touched_rows") + reported(pressing, "mean_robot_rows") +
                  reported(pressing, "mean_objects_rows")));
  // Beside the cube the lever is a robot island of its own (its hinge and its contacts with
  // the ground), the two cubes objects' islands (four contacts each).
  EXPECT_NEAR(reported(beside, "mean_objects_rows"), 24, 0.5);
  EXPECT_GE(reported(beside, "mean_robot_rows"), 5);
  EXPECT_NEAR(reported(pressing, "mean_objects_rows"), 12, 0.5) << "the lone cube";
}

TEST(Iterations, TheTouchedIslandMovesAsWithTheFullCountEverywhere) {
  const Outcome full = simulate(true, {{"iterations", "80"}});
  const Outcome split = simulate(true, {{"iterations", "80"}, {"untouched_iterations", "5"}});
  const Outcome coarse = simulate(true, {{"iterations", "5"}});
  EXPECT_LT(distance(full.lever, split.lever), 1e-4);
  EXPECT_LT(distance(full.pressed_cube, split.pressed_cube), 1e-4);
  // ... which 5 iterations everywhere would not give.
  EXPECT_GT(distance(full.lever, coarse.lever), 10 * distance(full.lever, split.lever));
  // The lone cube, solved with 5 iterations, still rests on the ground where it was put.
  EXPECT_NEAR(split.lone_cube[2], 0.05, 1.5e-3);
  EXPECT_LT(std::hypot(split.lone_cube[0], split.lone_cube[1] - 1), 1e-3);
}

TEST(Iterations, ObjectsAloneCanHaveTheirOwnCount) {
  const Outcome full = simulate(true, {{"iterations", "80"}});
  const Outcome split = simulate(true, {{"iterations", "80"}, {"object_iterations", "5"}});
  EXPECT_EQ(full.reports.count("mean_row_iterations"), 0u);
  // The lone cube's 12 rows get 5 iterations, the rest 80.
  const double rows = reported(split, "mean_touched_rows") + reported(split, "mean_robot_rows");
  EXPECT_NEAR(reported(split, "mean_row_iterations"),
              80 * rows + 5 * reported(split, "mean_objects_rows"), 1e-6);
  EXPECT_LT(distance(full.lever, split.lever), 1e-4);
  EXPECT_NEAR(split.lone_cube[2], 0.05, 1.5e-3);
}

TEST(Iterations, ALinkWithinTheTouchMarginOfAnObjectCountsAsTouching) {
  // Beside the cube the lever's bounding box stays 0.25 m from the cube's.
  const auto with_margin = [](const char* margin) {
    return simulate(
        false, {{"iterations", "80"}, {"untouched_iterations", "10"}, {"touch_margin", margin}});
  };
  EXPECT_EQ(reported(with_margin("0"), "touched_step_fraction"), 0.0);
  EXPECT_EQ(reported(with_margin("0.2"), "touched_step_fraction"), 0.0);
  EXPECT_EQ(reported(with_margin("0.3"), "touched_step_fraction"), 1.0);
}

TEST(Iterations, TheIslandsOfJointsNamedInFullIterationsAlwaysGetTheFullCount) {
  const Outcome named = simulate(
      false,
      {{"iterations", "80"}, {"untouched_iterations", "10"}, {"full_iterations", "arm/piv*"}});
  EXPECT_EQ(reported(named, "touched_step_fraction"), 1.0);
  EXPECT_EQ(reported(named, "mean_robot_rows"), 0.0);

  // A pattern that matches no joint is refused, whether or not the counts differ.
  for (const char* untouched : {"10", "80"}) {
    LeverScene s = lever_scene(false);
    expect_build_refused({{"iterations", "80"},
                          {"untouched_iterations", untouched},
                          {"full_iterations", "arm/elbow"}},
                         s.builder.scene(), {"full_iterations", "arm/elbow"});
  }
}

TEST(Iterations, IslandsNamedInDirectJointsAreSolvedExactly) {
  // The lever swings down beside the cube and lands on the ground: its island (hinge, then
  // ground contacts) by ODE's direct solver, the cubes by QuickStep at 5 iterations.
  const Outcome direct = simulate(false, {{"iterations", "80"},
                                          {"untouched_iterations", "5"},
                                          {"direct_joints", "arm/piv*"},
                                          {"solver_log", "true"}});
  const Outcome exact = simulate(false, {{"solver", "full"}});
  const Outcome coarse = simulate(false, {{"iterations", "80"}, {"untouched_iterations", "5"}});
  EXPECT_LT(distance(direct.lever, exact.lever), 1e-9);
  EXPECT_GT(distance(coarse.lever, exact.lever), 1e3 * distance(direct.lever, exact.lever));
  EXPECT_GE(reported(direct, "mean_direct_rows"), 5);
  EXPECT_EQ(reported(direct, "mean_robot_rows"), 0.0);
  EXPECT_EQ(reported(direct, "touched_step_fraction"), 0.0);
  // QuickStep's work is the cubes' alone: their rows at 5 iterations.
  EXPECT_NEAR(reported(direct, "mean_row_iterations"), 5 * reported(direct, "mean_objects_rows"),
              1e-6);
  EXPECT_NEAR(direct.lone_cube[2], 0.05, 1.5e-3);
}

TEST(Iterations, BadDirectJointsAreRefusedByName) {
  expect_configure_refused({{"direct_joints", "arm/pivot"}, {"solver", "full"}}, "direct_joints");
  expect_configure_refused({{"direct_joints", "arm/pivot"}, {"auto_disable", "true"}},
                           "direct_joints");
  LeverScene s = lever_scene(false);
  expect_build_refused({{"direct_joints", "arm/elbow"}}, s.builder.scene(),
                       {"direct_joints", "arm/elbow"});
}

TEST(Iterations, BadUntouchedCountsAreRefusedByName) {
  expect_configure_refused({{"untouched_iterations", "0"}}, "untouched_iterations");
  expect_configure_refused({{"iterations", "40"}, {"untouched_iterations", "41"}},
                           "untouched_iterations");
  expect_configure_refused({{"untouched_iterations", "ten"}}, "untouched_iterations");
  expect_configure_refused({{"untouched_iterations", "10"}, {"auto_disable", "true"}},
                           "auto_disable");
  expect_configure_refused({{"untouched_iterations", "10"}, {"solver", "full"}},
                           "untouched_iterations");
  expect_configure_refused({{"object_iterations", "0"}}, "object_iterations");
  expect_configure_refused({{"iterations", "40"}, {"object_iterations", "80"}},
                           "object_iterations");
  expect_configure_refused({{"object_iterations", "10"}, {"auto_disable", "true"}}, "auto_disable");
  expect_configure_refused({{"touch_margin", "-0.01"}}, "touch_margin");
  expect_configure_refused({{"touch_margin", "2"}}, "touch_margin");
}

TEST(Iterations, TouchedSorWRelaxesOnlyTheTouchedIsland) {
  const Outcome plain = simulate(true, {{"iterations", "10"}});
  const Outcome same = simulate(true, {{"iterations", "10"}, {"touched_sor_w", "1.3"}});
  EXPECT_EQ(plain.lever, same.lever) << "touched_sor_w equal to sor_w changes nothing";
  EXPECT_EQ(plain.lone_cube, same.lone_cube);
  // The pressing lever's island relaxed as if sor_w were 1.0 everywhere, the lone cube not.
  const Outcome touched = simulate(true, {{"iterations", "10"}, {"touched_sor_w", "1.0"}});
  const Outcome everywhere = simulate(true, {{"iterations", "10"}, {"sor_w", "1.0"}});
  EXPECT_LT(distance(touched.pressed_cube, everywhere.pressed_cube),
            0.1 * distance(plain.pressed_cube, everywhere.pressed_cube))
      << distance(touched.pressed_cube, everywhere.pressed_cube) << " against "
      << distance(plain.pressed_cube, everywhere.pressed_cube);
  EXPECT_NEAR(touched.lone_cube[2], 0.05, 1.5e-3);
  EXPECT_LT(std::hypot(touched.lone_cube[0], touched.lone_cube[1] - 1), 1e-3);
}

TEST(Iterations, BadTouchedSorWIsRefusedByName) {
  for (const char* value : {"0", "2", "-1", "fast"})
    expect_configure_refused({{"touched_sor_w", value}}, "touched_sor_w");
  expect_configure_refused({{"touched_sor_w", "1.8"}, {"solver", "full"}}, "touched_sor_w");
  expect_configure_refused({{"touched_sor_w", "1.8"}, {"auto_disable", "true"}}, "auto_disable");
}

}  // namespace cubsim::test
