// Failures are reported, not crashed on: the blow-up detector names the body, and bad
// parameters or scenes give a message naming what to fix.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scene_builder.hpp"

namespace cubsim::test {
namespace {

std::string failure_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Robustness, BlowUpDetectorNamesTheBodyAndTheTime) {
  SceneBuilder builder;
  builder.object("red_box", box(0.1, 0.1, 0.1), at(0, 0, 100), 0.2);
  // A runaway speed is whatever exceeds max_speed: free fall passes 5 m/s at t = 0.51 s.
  PhysicsHarness harness({{"max_speed", "5"}});
  harness.build(builder.scene());
  const std::string message = failure_of([&] { harness.step(1000); });
  EXPECT_NE(message.find("physics blew up: body 'red_box'"), std::string::npos) << message;
  EXPECT_NE(message.find("at t = 0.51"), std::string::npos) << message;
  EXPECT_NEAR(harness.time(), 0.509, 1e-9);  // the failing step did not complete
}

TEST(Robustness, NonFiniteStateIsReportedAsABlowUp) {
  SceneBuilder builder;
  builder.gravity(0, 0, std::numeric_limits<double>::max());
  builder.object("comet", sphere(0.1), at(0, 0, 0), 1.0);
  PhysicsHarness harness({{"max_speed", "1e308"}});
  harness.build(builder.scene());
  const std::string message = failure_of([&] { harness.step(100); });
  EXPECT_NE(message.find("body 'comet'"), std::string::npos) << message;
}

TEST(Robustness, UnknownSolverIsRefusedByName) {
  PhysicsHarness harness({{"solver", "fastest"}});
  const std::string message = failure_of([&] { harness.configure(); });
  EXPECT_NE(message.find("'solver' is 'fastest'; use \"quickstep\" or \"full\""), std::string::npos)
      << message;
}

TEST(Robustness, MalformedNumberIsRefusedByName) {
  PhysicsHarness harness({{"erp", "lots"}});
  const std::string message = failure_of([&] { harness.configure(); });
  EXPECT_NE(message.find("'erp'"), std::string::npos) << message;
}

TEST(Robustness, BadPositionGainsAreRefused) {
  PhysicsHarness harness({{"position_gains", "10 1"}});
  const std::string message = failure_of([&] { harness.configure(); });
  EXPECT_NE(message.find("position_gains"), std::string::npos) << message;
}

TEST(Robustness, NonFinitePoseInTheSceneNamesTheBody) {
  SceneBuilder builder;
  builder.object("ghost", box(0.1, 0.1, 0.1), at(0, std::nan(""), 1), 1.0);
  PhysicsHarness harness;
  const std::string message = failure_of([&] { harness.build(builder.scene()); });
  EXPECT_NE(message.find("body 'ghost'"), std::string::npos) << message;
}

TEST(Robustness, ZeroSizedGeomNamesTheBody) {
  SceneBuilder builder;
  builder.object("flat", box(0.1, 0.0, 0.1), at(0, 0, 1), 1.0);
  PhysicsHarness harness;
  const std::string message = failure_of([&] { harness.build(builder.scene()); });
  EXPECT_NE(message.find("body 'flat'"), std::string::npos) << message;
}

TEST(Robustness, JointMovingAStaticBodyIsRefused) {
  SceneBuilder builder;
  const int32_t table = builder.object("table", box(1, 1, 0.1), at(0, 0, 0.5), 0, true);
  JointSpec hinge;
  hinge.model = "table";
  hinge.name = "swivel";
  hinge.child = table;
  builder.joint(hinge);
  PhysicsHarness harness;
  const std::string message = failure_of([&] { harness.build(builder.scene()); });
  EXPECT_NE(message.find("'table/swivel'"), std::string::npos) << message;
}

TEST(Robustness, MasslessLinkGetsATinyMassAndStillFalls) {
  SceneBuilder builder;
  LinkSpec dummy;
  dummy.model = "robot";
  dummy.link = "marker";
  dummy.pose = at(0, 0, 5);
  dummy.mass = 0;
  dummy.inertia = {0, 0, 0, 0, 0, 0};
  const int32_t body = builder.link(dummy);
  PhysicsHarness harness;
  harness.build(builder.scene());
  harness.step(100);
  EXPECT_LT(harness.body_pose(body)[2], 5.0 - 0.04);
}

TEST(Robustness, MeshGeomIsSkippedWithAWarning) {
  SceneBuilder builder;
  Shape mesh;
  mesh.shape = CUBSIM_SHAPE_MESH;
  mesh.dims = {1, 1, 1};
  builder.object("statue", mesh, at(0, 0, 1), 1.0);
  PhysicsHarness harness;
  harness.build(builder.scene());
  bool warned = false;
  for (const std::string& line : harness.log())
    warned = warned || line.find("'statue' has a mesh") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace cubsim::test
