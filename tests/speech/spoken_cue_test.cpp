#include <gtest/gtest.h>

#include <speech/spoken_cue.hpp>

namespace {

using cubsim::speech::parse_spoken_cues;

TEST(SpokenCues, ParseShortAndFullVoicesSeparatedBySemicolons) {
  const auto cues = parse_spoken_cues(
      " 2.0|en-gb+m3|drop blue cube into basket ; 9.5 | en-us+f2-s150-p60 | reach red ball");
  ASSERT_EQ(cues.size(), 2u);
  EXPECT_DOUBLE_EQ(cues[0].start_time, 2.0);
  EXPECT_EQ(cues[0].voice.accent, "en-gb");
  EXPECT_EQ(cues[0].voice.variant, "m3");
  EXPECT_EQ(cues[0].voice.speed, 160);
  EXPECT_EQ(cues[0].voice.pitch, 50);
  EXPECT_EQ(cues[0].text, "drop blue cube into basket");
  EXPECT_DOUBLE_EQ(cues[1].start_time, 9.5);
  EXPECT_EQ(cues[1].voice.name(), "en-us+f2-s150-p60");
  EXPECT_EQ(cues[1].text, "reach red ball");
}

TEST(SpokenCues, AccentsWithHyphensKeepTheirName) {
  const auto cues = parse_spoken_cues("0|en-gb-scotland+f1|ball");
  ASSERT_EQ(cues.size(), 1u);
  EXPECT_EQ(cues[0].voice.accent, "en-gb-scotland");
  EXPECT_EQ(cues[0].voice.variant, "f1");
}

TEST(SpokenCues, BlankTextGivesNoCue) {
  EXPECT_TRUE(parse_spoken_cues("").empty());
  EXPECT_TRUE(parse_spoken_cues("   ").empty());
}

void expect_rejected(const std::string& say, const std::string& mention) {
  try {
    parse_spoken_cues(say);
    ADD_FAILURE() << "accepted '" << say << "'";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(mention), std::string::npos) << message;
  }
}

TEST(SpokenCues, BrokenCuesAreRefusedNamingTheFaultAndTheForm) {
  expect_rejected("2.0|en-gb+m3", "TIME|VOICE|TEXT");
  expect_rejected("2.0|en-gb+m3|ball|extra", "TIME|VOICE|TEXT");
  expect_rejected("soon|en-gb+m3|ball", "time 'soon'");
  expect_rejected("2s|en-gb+m3|ball", "time '2s'");
  expect_rejected("-1|en-gb+m3|ball", "time '-1'");
  expect_rejected("nan|en-gb+m3|ball", "time 'nan'");
  expect_rejected("2.0|en-gb+m3|  ", "no text");
  expect_rejected("2.0|en-gb|ball", "ACCENT+VARIANT");
  expect_rejected("2.0|+m3|ball", "ACCENT+VARIANT");
  expect_rejected("2.0|en-gb+m3-sfast-p50|ball", "speed and pitch");
  expect_rejected("2.0|en-gb+m3-s999-p50|ball", "speed must be");
  expect_rejected("1|en-gb+m3|ball;;2|en-gb+m3|cube", "empty spoken cue");
}

}  // namespace
