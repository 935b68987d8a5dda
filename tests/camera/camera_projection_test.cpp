// Geometry of the eye images: where a known point appears, stereo disparity, version and
// vergence, each against the pinhole model with the published intrinsics and camera pose.
#include <cmath>
#include <numbers>

#include "probe_run.hpp"

namespace {

using camera_test::project;
using camera_test::run_world;

constexpr double kDeg = std::numbers::pi / 180;
const char* const kWorld = "camera_probe.world.xml";

// Runs the probe on one target; fails the test when the run or the blob is missing.
nlohmann::json measure(const std::string& name, const std::string& extra) {
  const auto run = run_world(kWorld, name, extra);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(run.probe.is_object()) << run.output;
  if (!run.probe.is_object()) return nlohmann::json::object();
  EXPECT_GT(run.probe["left"]["pixels"].get<int>(), 4) << run.probe.dump();
  EXPECT_GT(run.probe["right"]["pixels"].get<int>(), 4) << run.probe.dump();
  return run.probe;
}

const std::string kFarGreen = "--set probe.target=far_green --set probe.channel=1";

std::string head(double version_deg, double vergence_deg) {
  return "--set 'icub_control.home_head=0 0 0 0 " + std::to_string(version_deg) + " " +
         std::to_string(vergence_deg) + "'";
}

TEST(EyeCameras, ImagesCarryTheDefaultIntrinsicsAndTheRenderTime) {
  const auto m = measure("intrinsics", "");
  ASSERT_TRUE(m.contains("left"));
  for (const char* eye : {"left", "right"}) {
    EXPECT_EQ(m[eye]["width"], 320);
    EXPECT_EQ(m[eye]["height"], 240);
    EXPECT_NEAR(m[eye]["fx"].get<double>(), 257.34, 0.01);
    EXPECT_NEAR(m[eye]["fy"].get<double>(), 257.34, 0.01);
    EXPECT_EQ(m[eye]["cx"], 160);
    EXPECT_EQ(m[eye]["cy"], 120);
    // Rendered at 30 Hz: the latest image at t = 0.3 s is at most one frame old.
    EXPECT_GT(m[eye]["stamp"].get<double>(), 0.3 - 1.0 / 30 - 1e-9);
  }
}

TEST(EyeCameras, SphereAppearsAtThePinholeProjectionInEachEye) {
  const auto m = measure("projection", "");
  ASSERT_TRUE(m.contains("left"));
  for (const char* eye : {"left", "right"}) {
    const Eigen::Vector2d predicted = project(m[eye], camera_test::target(m));
    EXPECT_NEAR(m[eye]["u"].get<double>(), predicted.x(), 1.0) << eye;
    EXPECT_NEAR(m[eye]["v"].get<double>(), predicted.y(), 1.0) << eye;
  }
}

TEST(EyeCameras, DisparityMatchesThe68mmBaseline) {
  const auto m = measure("disparity", "");
  ASSERT_TRUE(m.contains("left"));
  const Eigen::Vector3d left = camera_test::camera_pose(m["left"]).translation();
  const Eigen::Vector3d right = camera_test::camera_pose(m["right"]).translation();
  EXPECT_NEAR((left - right).norm(), 0.068, 0.0005);
  const double depth = camera_test::in_camera(m["left"], camera_test::target(m)).z();
  const double expected = m["left"]["fx"].get<double>() * 0.068 / depth;
  const double disparity = m["left"]["u"].get<double>() - m["right"]["u"].get<double>();
  EXPECT_GT(expected, 10);  // near enough for the test to tell
  EXPECT_NEAR(disparity, expected, 1.0);
  EXPECT_NEAR(m["left"]["v"].get<double>(), m["right"]["v"].get<double>(), 1.0);
}

TEST(EyeCameras, TenDegreesOfVersionMoveADistantImageAsARotationPredicts) {
  const auto straight = measure("version_0", kFarGreen + " " + head(0, 0));
  const auto turned = measure("version_10", kFarGreen + " " + head(10, 0));
  ASSERT_TRUE(straight.contains("left") && turned.contains("left"));
  for (const char* eye : {"left", "right"}) {
    const auto& k = straight[eye];
    const double fx = k["fx"], fy = k["fy"], cx = k["cx"], cy = k["cy"];
    // The ray of the blob, turned by the eye's 10° to the left (about the camera's -y).
    const Eigen::Vector3d ray((straight[eye]["u"].get<double>() - cx) / fx,
                              (straight[eye]["v"].get<double>() - cy) / fy, 1);
    const Eigen::Vector3d moved =
        Eigen::AngleAxisd(-10 * kDeg, Eigen::Vector3d::UnitY()).inverse() * ray;
    const double predicted_u = fx * moved.x() / moved.z() + cx;
    const double predicted_v = fy * moved.y() / moved.z() + cy;
    EXPECT_GT(turned[eye]["u"].get<double>() - straight[eye]["u"].get<double>(), 40) << eye;
    EXPECT_NEAR(turned[eye]["u"].get<double>(), predicted_u, 1.0) << eye;
    EXPECT_NEAR(turned[eye]["v"].get<double>(), predicted_v, 1.0) << eye;
  }
}

TEST(EyeCameras, VergenceMakesANearObjectMeetAtTheImageCentre) {
  // near_midline sits on the midline 0.3 m in front of the eyes' yaw axes.
  const double vergence_deg = 2 * std::atan(0.034 / 0.3) / kDeg;
  const std::string near = "--set probe.target=near_midline --set probe.channel=2";
  const auto parallel = measure("vergence_0", near + " " + head(0, 0));
  const auto verged = measure("vergence_on", near + " " + head(0, vergence_deg));
  ASSERT_TRUE(parallel.contains("left") && verged.contains("left"));
  for (const char* eye : {"left", "right"}) {
    EXPECT_GT(std::abs(parallel[eye]["u"].get<double>() - 160), 20) << eye;
    EXPECT_NEAR(verged[eye]["u"].get<double>(), verged[eye]["cx"].get<double>(), 1.0) << eye;
  }
}

}  // namespace
