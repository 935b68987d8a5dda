// The RGBA -> RGB step of the cameras: the fast shuffle gives the portable loop's bytes for any
// image size, the last pixels (which the shuffle leaves to the loop) included.
#include "rgba_to_rgb.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

TEST(RgbaToRgb, DropsEveryAlphaByteForAnySize) {
  std::mt19937 random(5);
  for (const size_t pixels : {0u, 1u, 3u, 4u, 5u, 6u, 7u, 9u, 31u, 76800u}) {
    std::vector<uint8_t> rgba(4 * pixels);
    for (uint8_t& byte : rgba) byte = static_cast<uint8_t>(random());
    std::vector<uint8_t> rgb(7, 0xab);  // resized to fit
    camera_osmesa::rgba_to_rgb(rgba, rgb);
    ASSERT_EQ(rgb.size(), 3 * pixels);
    std::vector<uint8_t> expected(3 * pixels);
    for (size_t i = 0; i < pixels; ++i)
      for (size_t c = 0; c < 3; ++c) expected[3 * i + c] = rgba[4 * i + c];
    EXPECT_EQ(rgb, expected) << pixels << " pixels";
    std::vector<uint8_t> portable(3 * pixels);
    camera_osmesa::rgba_to_rgb_portable(rgba.data(), portable.data(), pixels);
    EXPECT_EQ(portable, expected) << pixels << " pixels";
  }
}

}  // namespace
