#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <speech/corpus.hpp>
#include <speech/spectrum.hpp>
#include <speech/utterance_features.hpp>
#include <speech/vocabulary.hpp>

namespace {

std::vector<float> sine(double hz, int samples, double amplitude = 0.5) {
  std::vector<float> out;
  for (int i = 0; i < samples; ++i)
    out.push_back(static_cast<float>(amplitude * std::sin(2 * std::numbers::pi * hz * i / 8000)));
  return out;
}

TEST(Spectrum, ASinePeaksAtItsBin) {
  cubsim::speech::SpectrumAnalyser analyser(1024);
  const auto samples = sine(1000, 1024);  // 1000 Hz = bin 128 at 8 kHz
  Eigen::Index peak = 0;
  analyser.magnitudes(samples.data()).maxCoeff(&peak);
  EXPECT_EQ(peak, 128);
}

TEST(Features, SpeechIsFoundInSilenceAndNotInSteadyNoise) {
  std::vector<float> clip(8000, 0.0f);
  const auto burst = sine(300, 3000);
  std::copy(burst.begin(), burst.end(), clip.begin() + 2000);
  const auto span = cubsim::speech::find_speech(clip, 8000);
  ASSERT_TRUE(span);
  EXPECT_NEAR(static_cast<double>(span->begin), 2000, 80);
  EXPECT_NEAR(static_cast<double>(span->end), 5000, 80);
  EXPECT_FALSE(cubsim::speech::find_speech(sine(300, 8000), 8000));
  EXPECT_FALSE(cubsim::speech::find_speech(std::vector<float>(8000, 0.0f), 8000));
}

TEST(Features, AnUtteranceGivesTwentyStandardisedPatterns) {
  cubsim::speech::FeatureExtractor extractor({});
  std::vector<float> clip(8000, 0.0f);
  const auto burst = sine(700, 4000);
  std::copy(burst.begin(), burst.end(), clip.begin() + 2000);
  const auto patterns = extractor.temporal_patterns(clip);
  ASSERT_TRUE(patterns);
  EXPECT_EQ(patterns->rows(), 20);
  EXPECT_EQ(patterns->cols(), 24);
  EXPECT_NEAR(patterns->row(10).mean(), 0.0, 1e-9);
}

TEST(Corpus, VoiceNamesAndFileNamesRoundTrip) {
  const auto voice = cubsim::speech::parse_voice("en-gb-x-gbclan+f2-s150-p60");
  EXPECT_EQ(voice.accent, "en-gb-x-gbclan");
  EXPECT_EQ(voice.variant, "f2");
  EXPECT_EQ(voice.speed, 150);
  EXPECT_EQ(voice.pitch, 60);
  EXPECT_EQ(cubsim::speech::corpus_file_name("small blue ball", voice),
            "small_blue_ball__en-gb-x-gbclan+f2-s150-p60.wav");
  EXPECT_THROW(cubsim::speech::parse_voice("en-gb"), std::invalid_argument);
}

TEST(Vocabulary, TheThesisTablesHaveTheirSizes) {
  EXPECT_EQ(cubsim::speech::vocabulary("words").labels.size(), 20u);
  EXPECT_EQ(cubsim::speech::vocabulary("phrases").labels.size(), 13u);
  EXPECT_EQ(cubsim::speech::vocabulary("commands").labels.size(), 28u);
  EXPECT_THROW(cubsim::speech::vocabulary("numbers"), std::invalid_argument);
}

}  // namespace
