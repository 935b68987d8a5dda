// The hand finder on synthetic stereo pairs: a textured skin-coloured card in front of a grey
// textured wall, seen by two parallel pinhole eyes 68 mm apart, so the true hand point is known.
#include "reaching/hand_finder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "error_of.hpp"

namespace {

using namespace reaching;
namespace fs = std::filesystem;

constexpr double kBaseline = 0.068, kFocal = 257.34, kCardSide = 0.06, kWallDepth = 1.5;

fs::path scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("reaching_hand_finder_test_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Brightness patterns fixed to the surfaces (so both eyes see the same texture).
double card_shade(double x, double y) {
  return 0.75 + 0.25 * std::sin(x * 260) * std::cos(y * 190 + 1.3 * std::sin(x * 90));
}
double wall_shade(double x, double y) {
  return 0.5 + 0.3 * std::sin(x * 40 + std::cos(y * 55));
}

// The view of an eye at (eye_x, 0, 0) looking along +z (the optical frame is the world frame),
// of the card centred at `card` (fronto-parallel) when `with_card`.
cubsim::Image view(double eye_x, const Eigen::Vector3d& card, bool with_card = true) {
  cubsim::Image image;
  image.width = 320;
  image.height = 240;
  image.fx = image.fy = kFocal;
  image.cx = 160;
  image.cy = 120;
  image.pose = {eye_x, 0, 0, 1, 0, 0, 0};
  image.pixels.resize(320 * 240 * 3);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) {
      const double rx = (u - image.cx) / kFocal, ry = (v - image.cy) / kFocal;
      const double x = eye_x + rx * card.z(), y = ry * card.z();
      uint8_t* p = &image.pixels[static_cast<size_t>((v * 320 + u) * 3)];
      if (with_card && std::abs(x - card.x()) < kCardSide / 2 &&
          std::abs(y - card.y()) < kCardSide / 2) {
        const double s = card_shade(x - card.x(), y - card.y());  // skin: hue 26, sat 0.41
        p[0] = static_cast<uint8_t>(220 * s);
        p[1] = static_cast<uint8_t>(170 * s);
        p[2] = static_cast<uint8_t>(130 * s);
      } else {
        const auto g =
            static_cast<uint8_t>(255 * wall_shade(eye_x + rx * kWallDepth, ry * kWallDepth));
        p[0] = p[1] = p[2] = g;
      }
    }
  return image;
}

// Templates of the card cut around its centre's projection, with a depth offset file.
fs::path cut_templates(const std::string& name, double offset) {
  const fs::path dir = scratch_dir(name);
  const Eigen::Vector3d card(0.02, 0.01, 0.4);
  const Eigen::Vector2d centre = *project(view(0, card), card);
  EXPECT_TRUE(save_template(view(0, card), centre, 40, (dir / "right_hand_0.png").string()));
  std::ofstream(dir / "depth_offsets.csv") << "file,offset_m\nright_hand_0.png," << offset << "\n";
  return dir;
}

HandFinderSettings settings_for(const fs::path& templates, StereoMethod method) {
  HandFinderSettings s;
  s.template_files = {templates.string()};
  s.method = method;
  return s;
}

TEST(ReachingHandFinder, PatchStereoPlacesTheHandPointBehindTheSurfaceItSees) {
  const double offset = 0.03;
  HandFinder finder(settings_for(cut_templates("offset", offset), StereoMethod::patch_stereo));
  EXPECT_NEAR(finder.depth_offset(), offset, 1e-9);
  // The card elsewhere and nearer than where the template was cut.
  for (const Eigen::Vector3d& card :
       {Eigen::Vector3d(0.02, 0.01, 0.4), Eigen::Vector3d(-0.03, 0.04, 0.37),
        Eigen::Vector3d(0.05, -0.02, 0.45)}) {
    const auto seen = finder.locate(view(0, card), view(kBaseline, card));
    ASSERT_TRUE(seen) << "card at " << card.transpose();
    const Eigen::Vector3d expected = card + offset * card.normalized();
    EXPECT_LT((*seen - expected).norm(), 0.004) << "seen " << seen->transpose();
  }
}

TEST(ReachingHandFinder, AHandTheRightEyeDoesNotSeeIsNotPlaced) {
  HandFinder finder(settings_for(cut_templates("unseen", 0), StereoMethod::patch_stereo));
  const Eigen::Vector3d card(0.02, 0.01, 0.4);
  EXPECT_FALSE(finder.locate(view(0, card), view(kBaseline, card, false)));
}

TEST(ReachingHandFinder, TheEarlierTemplatePairsMethodStillFindsTheCard) {
  HandFinder finder(settings_for(cut_templates("pairs", 0), StereoMethod::template_pairs));
  const Eigen::Vector3d card(0.0, 0.02, 0.38);
  const auto seen = finder.locate(view(0, card), view(kBaseline, card));
  ASSERT_TRUE(seen);
  EXPECT_LT((*seen - card).norm(), 0.01);
}

TEST(ReachingHandFinder, BrokenInputIsRefusedByName) {
  EXPECT_NE(error_of([] { stereo_method_named("sonar"); }).find("sonar"), std::string::npos);
  const fs::path dir = cut_templates("broken", 0);
  std::ofstream(dir / "depth_offsets.csv") << "file,offset_m\nright_hand_0.png,deep\n";
  const std::string message =
      error_of([&] { HandFinder finder(settings_for(dir, StereoMethod::patch_stereo)); });
  EXPECT_NE(message.find("depth_offsets.csv:2"), std::string::npos) << message;
}

}  // namespace
