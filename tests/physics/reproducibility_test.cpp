// Determinism and checkpoints: the same scene stepped twice gives byte-identical joint
// trajectories; a saved state loaded into a fresh backend continues identically.
#include <gtest/gtest.h>

#include <cstring>

#include "refusal.hpp"
#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

// A busy scene: a position-controlled two-link arm sweeping through a pile of objects.
SceneBuilder busy_scene() {
  SceneBuilder builder;
  builder.ground(true);
  builder.object("table", box(1.0, 1.0, 0.1), at(0, 0, 0.4), 0, true);
  for (int i = 0; i < 6; ++i) {
    const double x = -0.3 + 0.12 * i;
    builder.object("box" + std::to_string(i), box(0.06, 0.06, 0.06),
                   at(x, 0.05 * (i % 2), 0.6 + 0.07 * i, 0.3 * i, 0, 0, 1), 0.1);
    builder.object("ball" + std::to_string(i), sphere(0.03), at(x, -0.15, 0.7 + 0.05 * i), 0.05);
  }
  LinkSpec upper{"arm", "upper", at(0, 0.4, 0.55), 0.5, {0.15, 0, 0}, {1e-3, 0, 0, 1e-3, 0, 1e-3},
                 {}};
  Shape rod = box(0.3, 0.03, 0.03);
  rod.pose = at(0.15, 0, 0);
  upper.shapes = {rod};
  const int32_t upper_body = builder.link(upper);
  LinkSpec lower = upper;
  lower.link = "lower";
  lower.pose = at(0.3, 0.4, 0.55);
  const int32_t lower_body = builder.link(lower);
  builder.joint({"arm",
                 "shoulder",
                 CUBSIM_JOINT_REVOLUTE,
                 -1,
                 upper_body,
                 {0, 0.4, 0.55},
                 {0, 0, 1},
                 true,
                 -2.5,
                 2.5,
                 10,
                 5,
                 0});
  builder.joint({"arm",
                 "elbow",
                 CUBSIM_JOINT_REVOLUTE,
                 upper_body,
                 lower_body,
                 {0.3, 0.4, 0.55},
                 {0, 0, 1},
                 true,
                 -2.5,
                 2.5,
                 10,
                 5,
                 0});
  return builder;
}

void command_sweep(PhysicsHarness& harness) {
  JointCommand c;
  c.modes = {CUBSIM_JOINT_MODE_POSITION, CUBSIM_JOINT_MODE_VELOCITY};
  c.values = {-2.0, 1.0};
  harness.publish("/arm/command", c);
}

// Every step's joint state and body poses, as raw bytes.
std::vector<uint8_t> record(PhysicsHarness& harness, int steps) {
  std::vector<uint8_t> bytes;
  auto append = [&](const std::vector<double>& values) {
    const auto* p = reinterpret_cast<const uint8_t*>(values.data());
    bytes.insert(bytes.end(), p, p + values.size() * sizeof(double));
  };
  for (int i = 0; i < steps; ++i) {
    harness.step();
    const auto state = harness.latest<JointState>("/arm/state").value();
    append(state.position);
    append(state.velocity);
    append(state.effort);
    append(harness.latest<Poses>("/physics/poses").value().poses);
  }
  return bytes;
}

}  // namespace

TEST(Reproducibility, SameSceneTwiceGivesByteIdenticalTrajectories) {
  SceneBuilder first_scene = busy_scene(), second_scene = busy_scene();
  PhysicsHarness first, second;  // alive together and stepped in turn
  first.build(first_scene.scene());
  second.build(second_scene.scene());
  command_sweep(first);
  command_sweep(second);
  std::vector<uint8_t> a, b;
  for (int chunk = 0; chunk < 10; ++chunk) {
    const auto x = record(first, 150);
    const auto y = record(second, 150);
    a.insert(a.end(), x.begin(), x.end());
    b.insert(b.end(), y.begin(), y.end());
  }
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size()), 0);
  // The scene did something worth comparing: the arm moved and objects touched.
  EXPECT_GT(std::abs(first.latest<JointState>("/arm/state")->position[0]), 1.0);
  EXPECT_FALSE(first.latest<Contacts>("/physics/contacts")->contacts.empty());
}

TEST(Reproducibility, SavedStateContinuesIdenticallyInAFreshBackend) {
  SceneBuilder scene = busy_scene(), copy = busy_scene();
  PhysicsHarness original;
  original.build(scene.scene());
  command_sweep(original);
  original.step(700);
  const std::vector<uint8_t> state = original.save_state();
  const auto expected = record(original, 800);

  PhysicsHarness restored;
  restored.build(copy.scene());
  restored.load_state(state);
  const auto continued = record(restored, 800);
  ASSERT_EQ(expected.size(), continued.size());
  size_t first = 0;
  while (first < expected.size() && expected[first] == continued[first]) ++first;
  EXPECT_EQ(first, expected.size()) << "diverges at step " << first / (expected.size() / 800)
                                    << ", byte " << first % (expected.size() / 800);
}

TEST(Reproducibility, StateOfAnotherSceneIsRefused) {
  SceneBuilder scene = busy_scene(), other;
  other.object("lonely", sphere(0.1), at(0, 0, 1), 1.0);
  PhysicsHarness original, restored;
  original.build(scene.scene());
  restored.build(other.scene());
  try {
    restored.load_state(original.save_state());
    FAIL() << "a state of another scene was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("saved from another world"), std::string::npos)
        << e.what();
  }
}

}  // namespace cubsim::test

namespace cubsim::test {

// sor_w is QuickStep's over-relaxation: ODE's own 1.3 given explicitly is today's behaviour to
// the bit, and another value reaches the solver (the trajectory changes).
TEST(Reproducibility, OverRelaxationDefaultIsOdesAndOtherValuesReachTheSolver) {
  auto trajectory = [](std::initializer_list<std::pair<const std::string, std::string>> params) {
    SceneBuilder scene = busy_scene();
    PhysicsHarness harness(params);
    harness.build(scene.scene());
    command_sweep(harness);
    return record(harness, 600);
  };
  const auto unset = trajectory({});
  EXPECT_EQ(trajectory({{"sor_w", "1.3"}}), unset);
  EXPECT_NE(trajectory({{"sor_w", "1.0"}}), unset);
}

TEST(Reproducibility, OverRelaxationOutsideTheOpenIntervalIsRefusedByName) {
  for (const char* value : {"0", "2", "-1"})
    expect_configure_refused({{"sor_w", value}}, {"sor_w"});
}

}  // namespace cubsim::test
