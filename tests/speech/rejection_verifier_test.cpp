// The rejection verifier (speech model file version 13; terms per word, version 15): a logistic
// regression over a recognition's scores, its threshold, its file form, and broken input refused.
#include "speech/rejection_verifier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace {

using cubsim::speech::RecognitionEvidence;
using cubsim::speech::RejectionVerifier;

// Evidence whose chosen word lies exp(template) from its template and exp(filler) nearer its
// template than the nearest filler does; the margins over the other words are alike.
RecognitionEvidence evidence(double log_template, double log_over_filler) {
  RecognitionEvidence e;
  e.template_distance = std::exp(log_template);
  e.filler_distance = e.template_distance / std::exp(log_over_filler);
  e.error = 0.5;
  e.chosen = e.error + e.template_distance;
  e.runner_up = e.cohort = 2 * e.chosen;
  return e;
}

// Known words heard right lie near (0, 0) on both scores, unknown words near (1.5, 1.5); each
// score alone overlaps a lot.
std::vector<RecognitionEvidence> sample(bool known, int count, std::mt19937& rng) {
  std::normal_distribution<double> spread(known ? 0.0 : 1.5, 1.0);
  std::vector<RecognitionEvidence> out;
  for (int i = 0; i < count; ++i) out.push_back(evidence(spread(rng), spread(rng)));
  return out;
}

// The share of `known` accepted at the threshold that rejects 0.9 of `unknown`, by `score`.
template <typename Score>
double accepted_at_nine_tenths_rejected(const std::vector<RecognitionEvidence>& known,
                                        const std::vector<RecognitionEvidence>& unknown,
                                        Score score) {
  std::vector<double> u;
  for (const auto& e : unknown) u.push_back(score(e));
  std::sort(u.begin(), u.end());
  const double threshold = u[static_cast<size_t>(0.9 * double(u.size()))];
  return static_cast<double>(std::count_if(known.begin(), known.end(),
                                           [&](const auto& e) { return score(e) > threshold; })) /
         static_cast<double>(known.size());
}

// Weighing both scores at once keeps far more known words than a threshold on either, on
// evidence it was not fitted on.
TEST(RejectionVerifier, WeighsEveryScoreAtOnce) {
  std::mt19937 rng(3);
  const auto verifier = RejectionVerifier::fit(sample(true, 2000, rng), sample(false, 2000, rng));
  const auto known = sample(true, 4000, rng), unknown = sample(false, 4000, rng);
  const double both = accepted_at_nine_tenths_rejected(
      known, unknown, [&](const RecognitionEvidence& e) { return verifier.log_odds(e); });
  const double distance_alone = accepted_at_nine_tenths_rejected(
      known, unknown, [](const RecognitionEvidence& e) { return -e.template_distance; });
  const double filler_alone = accepted_at_nine_tenths_rejected(
      known, unknown,
      [](const RecognitionEvidence& e) { return e.filler_distance / e.template_distance; });
  // Analytically: 0.59 for one score, 0.80 for their sum.
  EXPECT_NEAR(distance_alone, 0.59, 0.03);
  EXPECT_NEAR(filler_alone, 0.59, 0.03);
  EXPECT_NEAR(both, 0.80, 0.03);
}

// Even odds at the fitted threshold 0: most known words accepted, most unknown ones rejected;
// a higher threshold accepts fewer.
TEST(RejectionVerifier, AcceptsAboveItsThreshold) {
  std::mt19937 rng(5);
  auto verifier = RejectionVerifier::fit(sample(true, 1000, rng), sample(false, 1000, rng));
  EXPECT_DOUBLE_EQ(verifier.threshold(), 0.0);
  EXPECT_TRUE(verifier.accepts(evidence(-1, -1)));
  EXPECT_FALSE(verifier.accepts(evidence(2.5, 2.5)));
  verifier.set_threshold(verifier.log_odds(evidence(-1, -1)) + 1e-9);
  EXPECT_FALSE(verifier.accepts(evidence(-1, -1)));
  EXPECT_TRUE(verifier.accepts(evidence(-2, -2)));
}

// A score that cannot be compared (a trajectory of another length) is never accepted; without
// fillers the filler score weighs nothing.
TEST(RejectionVerifier, RejectsEvidenceWithoutFiniteScores) {
  std::mt19937 rng(9);
  const auto verifier = RejectionVerifier::fit(sample(true, 500, rng), sample(false, 500, rng));
  RecognitionEvidence broken = evidence(-2, -2);
  broken.chosen = std::numeric_limits<double>::infinity();
  EXPECT_EQ(broken.features().size(), 0);
  EXPECT_EQ(verifier.log_odds(broken), -std::numeric_limits<double>::infinity());
  EXPECT_FALSE(verifier.accepts(broken));
  RecognitionEvidence without_fillers = evidence(0, 0);
  without_fillers.filler_distance = std::numeric_limits<double>::infinity();
  ASSERT_EQ(without_fillers.features().size(), RejectionVerifier::kFeatures);
  EXPECT_EQ(without_fillers.features()(3), 0.0);
}

TEST(RejectionVerifier, KeepsItsWeightsThroughSaveAndLoad) {
  std::mt19937 rng(11);
  auto verifier = RejectionVerifier::fit(sample(true, 300, rng), sample(false, 300, rng));
  verifier.set_threshold(0.7);
  cubsim::StateWriter out("speech.model", 13);
  verifier.save(out);
  RejectionVerifier{}.save(out);
  const std::vector<uint8_t> bytes = out.bytes();
  cubsim::StateReader in(bytes, "speech.model", 13, 13);
  const auto loaded = RejectionVerifier::load(in);
  EXPECT_TRUE(RejectionVerifier::load(in).empty());
  EXPECT_DOUBLE_EQ(loaded.threshold(), 0.7);
  for (const auto& e : sample(false, 50, rng))
    EXPECT_DOUBLE_EQ(loaded.log_odds(e), verifier.log_odds(e));
}

TEST(RejectionVerifier, RefusesWhatItCannotFit) {
  std::mt19937 rng(13);
  const auto known = sample(true, 50, rng);
  EXPECT_THROW(RejectionVerifier::fit(known, {}), std::invalid_argument);
  EXPECT_THROW(RejectionVerifier::fit({}, known), std::invalid_argument);
  EXPECT_THROW(RejectionVerifier::fit(known, sample(false, 50, rng), 0.0), std::invalid_argument);
  std::vector<RecognitionEvidence> unscorable(10, evidence(0, 0));
  for (auto& e : unscorable) e.template_distance = std::nan("");
  EXPECT_THROW(RejectionVerifier::fit(known, unscorable), std::invalid_argument);
}

// With a term per word: unknown words are always heard as word 0, and score alike otherwise,
// so word 1 is accepted further from its templates than word 0; without the terms both alike.
TEST(RejectionVerifier, ABiasPerWordAcceptsAWordNoUnknownOneIsHeardAs) {
  std::mt19937 rng(17);
  auto known = sample(true, 1000, rng), unknown = sample(false, 1000, rng);
  for (size_t i = 0; i < known.size(); ++i) known[i].word = static_cast<int>(i % 2);
  for (auto& e : unknown) e.word = 0;
  const auto with_words = RejectionVerifier::fit(known, unknown, 0.01, 2);
  const auto without = RejectionVerifier::fit(known, unknown);
  EXPECT_EQ(with_words.word_terms(), 2);
  EXPECT_EQ(without.word_terms(), 0);
  RecognitionEvidence as_word_0 = evidence(0.75, 0.75), as_word_1 = as_word_0;
  as_word_0.word = 0;
  as_word_1.word = 1;
  EXPECT_GT(with_words.log_odds(as_word_1), with_words.log_odds(as_word_0) + 1);
  EXPECT_DOUBLE_EQ(without.log_odds(as_word_1), without.log_odds(as_word_0));
  // A word it has no term for is not accepted.
  RecognitionEvidence unknown_word = as_word_1;
  unknown_word.word = 2;
  EXPECT_EQ(with_words.log_odds(unknown_word), -std::numeric_limits<double>::infinity());
  EXPECT_THROW(RejectionVerifier::fit(known, unknown, 0.01, -1), std::invalid_argument);
  // Its terms survive a save and a load.
  cubsim::StateWriter out("speech.model", 15);
  with_words.save(out);
  const std::vector<uint8_t> bytes = out.bytes();
  cubsim::StateReader in(bytes, "speech.model", 15, 15);
  const auto loaded = RejectionVerifier::load(in);
  EXPECT_EQ(loaded.word_terms(), 2);
  EXPECT_DOUBLE_EQ(loaded.log_odds(as_word_1), with_words.log_odds(as_word_1));
}

// A stored verifier with the wrong number of weights, or weights that are not numbers, is
// refused rather than heard with.
TEST(RejectionVerifier, RefusesAnImplausibleStoredVerifier) {
  const auto stored = [](int32_t features, std::vector<double> weights, std::vector<double> scale) {
    cubsim::StateWriter out("speech.model", 13);
    out.put(features);
    out.put(std::vector<double>(6, 0.0));
    out.put(scale);
    out.put(weights);
    out.put(0.0);
    out.put(0.0);
    return out.bytes();
  };
  const auto load = [](const std::vector<uint8_t>& bytes) {
    cubsim::StateReader in(bytes, "speech.model", 13, 13);
    return RejectionVerifier::load(in);
  };
  EXPECT_FALSE(load(stored(6, std::vector<double>(6, 1.0), std::vector<double>(6, 1.0))).empty());
  EXPECT_THROW(load(stored(5, std::vector<double>(6, 1.0), std::vector<double>(6, 1.0))),
               std::runtime_error);
  EXPECT_THROW(load(stored(8, std::vector<double>(8, 1.0), std::vector<double>(8, 1.0))),
               std::runtime_error);  // 8 weights, 6 means
  EXPECT_THROW(load(stored(6, std::vector<double>(6, std::nan("")), std::vector<double>(6, 1.0))),
               std::runtime_error);
  EXPECT_THROW(load(stored(6, std::vector<double>(6, 1.0), std::vector<double>(6, 0.0))),
               std::runtime_error);
}

}  // namespace
