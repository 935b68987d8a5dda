#include <cubsim/cubsim.h>
#include <gtest/gtest.h>

#include "test_paths.hpp"
#include "world_spec.hpp"

namespace cubsim::host {
namespace {

using test::data_file;

class WorldLoader : public ::testing::Test {
 protected:
  WorldSpec world = load_world(data_file("arm.world.xml"));
};

TEST_F(WorldLoader, ReadsWorldAttributesAndPhysics) {
  EXPECT_EQ(world.name, "arm_on_table");
  EXPECT_EQ(world.seed, 42u);
  EXPECT_EQ(world.gravity, (std::array<double, 3>{0, 0, -9.8}));
  EXPECT_TRUE(world.ground_plane);
  EXPECT_DOUBLE_EQ(world.step, 0.002);
  EXPECT_EQ(world.physics.instance, "physics");
  EXPECT_EQ(world.physics.plugin, "physics_ode");
  EXPECT_EQ(world.physics.params.size(), 4u) << "substeps, solver, mu, iterations; not step";
  EXPECT_EQ(world.physics.params.at("substeps").value, "2");
  EXPECT_EQ(world.physics.params.at("solver").value, "quickstep");
  EXPECT_EQ(world.physics.params.at("iterations").value, "40");
  EXPECT_EQ(world.physics.params.at("iterations").where.line, 3);
  EXPECT_NE(world.physics.params.at("iterations").where.file.find("arm.world.xml"),
            std::string::npos);
}

TEST_F(WorldLoader, ReadsRobotsObjectsAndLights) {
  ASSERT_EQ(world.robots.size(), 2u);
  EXPECT_EQ(world.robots[0].name, "left");
  EXPECT_TRUE(world.robots[0].fixed_base);
  EXPECT_FALSE(world.robots[1].fixed_base);
  EXPECT_EQ(world.robots[0].model.name, "arm");
  EXPECT_TRUE(world.robots[0].pose.position.isApprox(Eigen::Vector3d(1, 2, 0)));
  ASSERT_EQ(world.objects.size(), 4u);
  const ObjectSpec& box = world.objects[0];
  EXPECT_EQ(box.geoms[0].geometry.shape, CUBSIM_SHAPE_BOX);
  EXPECT_EQ(box.geoms[0].geometry.dims, (std::array<double, 3>{0.1, 0.2, 0.3}));
  EXPECT_DOUBLE_EQ(box.mass, 0.6);
  EXPECT_DOUBLE_EQ(box.mu, 0.5);
  EXPECT_DOUBLE_EQ(box.bounce, 0.1);
  EXPECT_EQ(box.rgba, (std::array<float, 4>{1, 0, 0, 1}));
  EXPECT_DOUBLE_EQ(world.objects[1].mu, -1) << "absent: the world's default";
  EXPECT_EQ(world.objects[2].rgba[3], 0.5f);
  EXPECT_TRUE(world.objects[3].is_static);
  ASSERT_EQ(world.lights.size(), 1u);
  EXPECT_TRUE(world.lights[0].directional);
  EXPECT_EQ(world.lights[0].rgb, (std::array<float, 3>{0.5f, 0.5f, 0.5f}));
}

TEST_F(WorldLoader, ReadsPluginsInOrderWithDefaults) {
  ASSERT_EQ(world.plugins.size(), 2u);
  const PluginSpec& first = world.plugins[0];
  EXPECT_EQ(first.instance, "log1");
  EXPECT_EQ(first.plugin, "logger");
  EXPECT_DOUBLE_EQ(first.rate_hz, 100);
  EXPECT_EQ(first.library, data_file("lib/liblogger.so").lexically_normal());
  EXPECT_EQ(first.params.at("ports").value, "/physics/poses");
  EXPECT_EQ(first.params.at("ports").where.line, 14);
  EXPECT_EQ(world.plugins[1].instance, "logger") << "instance defaults to the name";
  EXPECT_DOUBLE_EQ(world.plugins[1].rate_hz, 0);
  EXPECT_TRUE(world.plugins[1].library.empty());
}

TEST_F(WorldLoader, OverridesSetAndAddParameters) {
  apply_override(world, "log1.ports=/a,/b");
  apply_override(world, "logger.verbose=true");
  apply_override(world, "physics.erp=0.3");
  EXPECT_EQ(world.plugins[0].params.at("ports").value, "/a,/b");
  EXPECT_EQ(world.plugins[1].params.at("verbose").value, "true");
  EXPECT_EQ(world.physics.params.at("erp").value, "0.3");
}

TEST_F(WorldLoader, PhysicsStepOverrideSetsTheWorldStep) {
  apply_override(world, "physics.step=0.005");
  EXPECT_DOUBLE_EQ(world.step, 0.005);
  EXPECT_EQ(world.physics.params.count("step"), 0u);
}

TEST_F(WorldLoader, BadOverridesAreClearErrors) {
  EXPECT_THROW(apply_override(world, "nobody.x=1"), LoadError);
  EXPECT_THROW(apply_override(world, "no_equals_sign"), LoadError);
  EXPECT_THROW(apply_override(world, "physics=1"), LoadError);
  EXPECT_THROW(apply_override(world, ".x=1"), LoadError);
  EXPECT_THROW(apply_override(world, "physics.step=fast"), LoadError);
  EXPECT_THROW(apply_override(world, "physics.step=-1"), LoadError);
  try {
    apply_override(world, "vision.threshold=3");
    FAIL();
  } catch (const LoadError& error) {
    EXPECT_NE(std::string(error.what()).find("no plugin instance 'vision'"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("log1"), std::string::npos) << "lists instances";
  }
}

}  // namespace
}  // namespace cubsim::host
