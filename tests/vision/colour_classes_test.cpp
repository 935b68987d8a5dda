// HSV colour classes: the built-in ranges tell the four object colours from each other, from the
// brown table and from grey; ranges parsed from parameters, hue intervals through 0.
#include "colour_classes.hpp"

#include <gtest/gtest.h>

namespace {

int class_of(uint8_t r, uint8_t g, uint8_t b, const std::vector<vision::ColourClass>& classes) {
  return vision::classify_pixels(cv::Mat3b(1, 1, cv::Vec3b(r, g, b)), classes)(0, 0);
}

std::string name_of(uint8_t r, uint8_t g, uint8_t b) {
  const auto classes = vision::default_colour_classes();
  const int k = class_of(r, g, b, classes);
  return k < 0 ? "none" : classes[static_cast<size_t>(k)].name;
}

TEST(ColourClasses, BuiltInRangesUnderWhiteLightAndShade) {
  for (double shade : {1.0, 0.6, 0.3}) {
    const auto s = [&](double v) { return static_cast<uint8_t>(v * 255 * shade); };
    EXPECT_EQ(name_of(s(0.9), s(0.1), s(0.1)), "red") << shade;
    EXPECT_EQ(name_of(s(0.1), s(0.8), s(0.2)), "green") << shade;
    EXPECT_EQ(name_of(s(0.1), s(0.2), s(0.9)), "blue") << shade;
    EXPECT_EQ(name_of(s(0.9), s(0.85), s(0.1)), "yellow") << shade;
    EXPECT_EQ(name_of(s(0.6), s(0.4), s(0.2)), "none") << "table, shade " << shade;
    EXPECT_EQ(name_of(s(0.5), s(0.5), s(0.5)), "none") << "grey, shade " << shade;
  }
}

TEST(ColourClasses, ParsedRangesWrapThroughZero) {
  const std::vector<vision::ColourClass> classes{
      vision::parse_colour_class("pink", {330, 20, 0.2, 1, 0.2, 1})};
  EXPECT_EQ(class_of(255, 100, 150, classes), 0);  // hue ~ 340
  EXPECT_EQ(class_of(255, 120, 60, classes), 0);   // hue ~ 18
  EXPECT_EQ(class_of(60, 255, 60, classes), -1);
  EXPECT_THROW(vision::parse_colour_class("bad", {1, 2, 3}), std::runtime_error);
}

}  // namespace
