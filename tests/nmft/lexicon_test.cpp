#include "nmft/lexicon.hpp"

#include <gtest/gtest.h>

#include <set>

using nmft::Lexicon;

TEST(Lexicon, GivesDistinctConsonantVowelConsonantWords) {
  std::mt19937_64 rng(4);
  const Lexicon lexicon(112, rng);
  const std::set<std::string> unique(lexicon.words().begin(), lexicon.words().end());
  EXPECT_EQ(unique.size(), 112u);
  for (const auto& w : lexicon.words()) {
    ASSERT_EQ(w.size(), 3u);
    EXPECT_NE(std::string("AEIOU").find(w[1]), std::string::npos) << w;
    EXPECT_EQ(std::string("AEIOU").find(w[0]), std::string::npos) << w;
  }
}

TEST(Lexicon, WordFeaturesAreDistinctAndDecodeBack) {
  const Lexicon lexicon({"XUS", "GAP", "HES", "LET"});
  EXPECT_DOUBLE_EQ(Lexicon::feature_of("BAB"), 0.0);
  EXPECT_DOUBLE_EQ(Lexicon::feature_of("ZUZ"), 1.0);
  for (int w = 0; w < 4; ++w) EXPECT_EQ(lexicon.nearest(lexicon.feature(w) + 1e-5), w);
  EXPECT_THROW(Lexicon({"ABC"}), std::invalid_argument);
  EXPECT_THROW(Lexicon::feature_of("XU"), std::invalid_argument);
}
