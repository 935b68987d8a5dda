// The camera plugin as a user meets it: runs without a display, reproducible images, the
// screen, and clear errors for bad configuration.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "probe_run.hpp"

namespace {

using camera_test::run_world;

const char* const kWorld = "camera_probe.world.xml";

TEST(EyeCameras, RunWithoutDisplayAndPublishBothEyes) {
  // CUBSIM_EXE runs cubsim under `env -u DISPLAY`: there is no X server to fall back on.
  const auto run = run_world(kWorld, "no_display");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(run.probe.is_object()) << run.output;
  EXPECT_GT(run.probe["left"]["pixels"].get<int>(), 4);
  EXPECT_NE(run.probe["left"]["digest"], run.probe["right"]["digest"]);
}

TEST(EyeCameras, SameWorldAndSeedGiveByteIdenticalImages) {
  const auto first = run_world(kWorld, "repeat_1", "--seed 7");
  const auto second = run_world(kWorld, "repeat_2", "--seed 7");
  ASSERT_TRUE(first.probe.is_object() && second.probe.is_object()) << first.output;
  EXPECT_EQ(first.probe["left"]["digest"], second.probe["left"]["digest"]);
  EXPECT_EQ(first.probe["right"]["digest"], second.probe["right"]["digest"]);
}

// A view nobody reads costs a render for nothing: the wide view is skipped unless recorded,
// while the eyes the probe reads are rendered every frame.
TEST(EyeCameras, ViewNobodyReadsIsRenderedOnlyWhenRecorded) {
  const std::string wide = "--set 'camera.wide_pose=1.6 -1.2 1.4 0 0.35 2.5' ";
  const auto unread = run_world(kWorld, "wide_unread", wide);
  ASSERT_EQ(unread.exit_code, 0) << unread.output;
  ASSERT_TRUE(unread.probe.is_object() && unread.camera.is_object()) << unread.output;
  EXPECT_GT(unread.probe["left"]["pixels"].get<int>(), 4);
  EXPECT_GE(unread.camera["frames"].get<double>(), 5);  // the probe ends the run at 0.3 s
  EXPECT_EQ(unread.camera["unread_views_skipped"], unread.camera["frames"]);

  const auto frames = std::filesystem::path(SCRATCH_DIR) / "wide_recorded_frames";
  std::filesystem::remove_all(frames);
  const auto recorded = run_world(kWorld, "wide_recorded", wide + "--record " + frames.string());
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  EXPECT_EQ(recorded.camera["unread_views_skipped"].get<double>(), 0);
  EXPECT_FALSE(std::filesystem::is_empty(frames / "icub_cam_wide"));
}

// Geoms wholly outside an eye's view (the robot's legs, most of its body) are not drawn: the
// images stay the same to the byte.
TEST(EyeCameras, GeomsOutOfViewAreLeftOutWithoutChangingAPixel) {
  const auto culled = run_world(kWorld, "culled", "--seed 7");
  const auto all = run_world(kWorld, "not_culled", "--seed 7 --set camera.cull=false");
  ASSERT_TRUE(culled.probe.is_object() && all.probe.is_object()) << culled.output << all.output;
  EXPECT_EQ(culled.probe["left"]["digest"], all.probe["left"]["digest"]);
  EXPECT_EQ(culled.probe["right"]["digest"], all.probe["right"]["digest"]);
  const double triangles = all.camera["triangles"].get<double>();
  EXPECT_DOUBLE_EQ(all.camera["mean_drawn_triangles"].get<double>(), triangles - 800)
      << "everything but the floor's 800 (drawn apart) when nothing is left out";
  EXPECT_LT(culled.camera["mean_drawn_triangles"].get<double>(), 0.7 * (triangles - 800));
  // Where a step's CPU went, per stage; drawing and rasterising are never free.
  const auto& stages = culled.camera["stage_cpu_ms"];
  for (const char* stage : {"pose", "draw", "finish", "convert", "publish"}) {
    ASSERT_TRUE(stages.contains(stage)) << stage << " in " << stages.dump();
    EXPECT_GE(stages[stage].get<double>(), 0.0) << stage;
  }
  EXPECT_GT(stages["draw"].get<double>() + stages["finish"].get<double>(), 0.0);

  const auto bad = run_world(kWorld, "cull_bad", "--set camera.cull=sometimes");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("cull"), std::string::npos) << bad.output;
}

// The robot's own links can be tessellated more coarsely than the objects: the robot's triangles
// fall, the objects' spheres keep theirs and look the same to the pixel.
TEST(EyeCameras, RobotLinksTakeTheirOwnTessellation) {
  const auto fine = run_world(kWorld, "robot_fine", "--seed 7");
  const auto coarse = run_world(kWorld, "robot_coarse",
                                "--seed 7 --set camera.robot_slices=8 --set camera.robot_stacks=6");
  const auto coarse_objects =
      run_world(kWorld, "objects_coarse",
                "--seed 7 --set camera.slices=8 --set camera.stacks=6 --set camera.robot_slices=16 "
                "--set camera.robot_stacks=10");
  ASSERT_TRUE(fine.camera.is_object() && coarse.camera.is_object() &&
              coarse_objects.camera.is_object())
      << fine.output << coarse.output << coarse_objects.output;
  const double triangles = fine.camera["triangles"].get<double>();
  EXPECT_LT(coarse.camera["triangles"].get<double>(), triangles);
  // The world's three spheres alone follow slices and stacks: 16 x (2 x 10 - 2) triangles each
  // at 16 x 10, 8 x (2 x 6 - 2) at 8 x 6.
  EXPECT_DOUBLE_EQ(coarse_objects.camera["triangles"].get<double>(),
                   triangles - 3 * (16 * 18 - 8 * 10));
  for (const char* eye : {"left", "right"}) {
    EXPECT_EQ(coarse.probe[eye]["pixels"], fine.probe[eye]["pixels"]) << eye;
    EXPECT_EQ(coarse.probe[eye]["u"], fine.probe[eye]["u"]) << eye;
    EXPECT_EQ(coarse.probe[eye]["v"], fine.probe[eye]["v"]) << eye;
  }

  const auto bad = run_world(kWorld, "robot_slices_bad", "--set camera.robot_slices=2");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("'robot_slices' must be >= 3"), std::string::npos) << bad.output;
  const auto bad_stacks = run_world(kWorld, "robot_stacks_bad", "--set camera.robot_stacks=1");
  EXPECT_NE(bad_stacks.exit_code, 0);
  EXPECT_NE(bad_stacks.output.find("'robot_stacks' >= 2"), std::string::npos) << bad_stacks.output;
  const auto bad_number = run_world(kWorld, "robot_slices_nan", "--set camera.robot_slices=fine");
  EXPECT_NE(bad_number.exit_code, 0);
  EXPECT_NE(bad_number.output.find("robot_slices"), std::string::npos) << bad_number.output;
}

TEST(EyeCameras, UnknownEyeSensorIsAClearError) {
  const auto run = run_world(kWorld, "unknown_sensor", "--set camera.left_sensor=third_eye");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("no camera sensor 'third_eye'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("icub/left_eye"), std::string::npos) << run.output;
}

TEST(EyeCameras, MissingScreenImageIsAClearError) {
  const auto run = run_world(kWorld, "missing_screen",
                             "--set 'camera.screen_pose=1 0 1 0 0 0' "
                             "--set camera.screen_image=/nonexistent/picture.png");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("/nonexistent/picture.png"), std::string::npos) << run.output;
}

TEST(EyeCameras, ScreenShowsItsImageToTheEyes) {
  const auto dir = std::filesystem::path(SCRATCH_DIR) / "screen_picture";
  std::filesystem::create_directories(dir);
  const auto picture = dir / "blue.png";
  cv::imwrite(picture.string(), cv::Mat(60, 80, CV_8UC3, cv::Scalar(230, 20, 10)));  // BGR: blue
  const std::string screen =
      "--set 'camera.screen_pose=0.9 0 1.0 0 0 0' --set camera.screen_size='0.4 0.3' "
      "--set camera.screen_image=" +
      picture.string() + " --set probe.channel=2";
  const auto run = run_world(kWorld, "screen", screen);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(run.probe.is_object()) << run.output;
  // A 0.4 m x 0.3 m screen about 0.85 m away covers thousands of pixels of each eye.
  EXPECT_GT(run.probe["left"]["pixels"].get<int>(), 3000);
  EXPECT_GT(run.probe["right"]["pixels"].get<int>(), 3000);
}

}  // namespace
