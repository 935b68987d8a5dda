#include <gtest/gtest.h>

#include <speech/utterance_segmenter.hpp>

namespace {

using cubsim::speech::UtteranceSegmenter;

std::vector<float> block(float level) {
  std::vector<float> samples(1024);
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = i % 2 ? level : -level;
  return samples;
}

TEST(UtteranceSegmenter, KeepsTheOnsetAndBridgesOneQuietBlock) {
  UtteranceSegmenter segmenter(0.01, 2, 100000);
  EXPECT_FALSE(segmenter.feed(block(0.0f)));
  EXPECT_FALSE(segmenter.feed(block(0.005f)));  // the soft onset, below the threshold
  EXPECT_FALSE(segmenter.feed(block(0.2f)));
  EXPECT_FALSE(segmenter.feed(block(0.0f)));  // a pause between two words
  EXPECT_FALSE(segmenter.feed(block(0.2f)));
  EXPECT_FALSE(segmenter.feed(block(0.0f)));
  const auto utterance = segmenter.feed(block(0.0f));
  ASSERT_TRUE(utterance);
  EXPECT_EQ(utterance->size(), 6u * 1024);  // onset, loud, pause, loud, two quiet
  EXPECT_FLOAT_EQ(std::abs((*utterance)[1]), 0.005f);
  EXPECT_FALSE(segmenter.feed(block(0.0f)));
}

TEST(UtteranceSegmenter, ClosesAnUtteranceThatNeverGoesQuiet) {
  UtteranceSegmenter segmenter(0.01, 2, 4096);
  int closed = 0;
  for (int b = 0; b < 20; ++b) closed += segmenter.feed(block(0.3f)).has_value();
  EXPECT_GE(closed, 4);
}

TEST(UtteranceSegmenter, RefusesSettingsThatCannotWork) {
  EXPECT_THROW(UtteranceSegmenter(0.0, 2, 1000), std::invalid_argument);
  EXPECT_THROW(UtteranceSegmenter(0.01, 0, 1000), std::invalid_argument);
  EXPECT_THROW(UtteranceSegmenter(0.01, 2, 0), std::invalid_argument);
}

}  // namespace
