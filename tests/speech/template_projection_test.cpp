// The template projection (speech model file version 12): linear discriminant analysis over
// (word, step) classes or any labelled rows (phonemes), the map kept as stored, and broken
// input refused.
#include "speech/template_projection.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using cubsim::nn::Sequence;
using cubsim::speech::TemplateProjection;

// Two words of 4 steps and 3 features: feature 0 tells the words apart (0 or 1), feature 1 is
// a voice's offset, large and the same for both words, feature 2 small noise.
std::vector<std::vector<Sequence>> two_words_in_many_voices(int voices) {
  std::mt19937 rng(7);
  std::normal_distribution<double> voice(0.0, 3.0), noise(0.0, 0.1);
  std::vector<std::vector<Sequence>> by_word(2);
  for (int v = 0; v < voices; ++v) {
    const double offset = voice(rng);
    for (int w = 0; w < 2; ++w) {
      Sequence u(4, 3);
      for (int t = 0; t < 4; ++t) u.row(t) << w + noise(rng), offset + noise(rng), noise(rng);
      by_word[static_cast<size_t>(w)].push_back(u);
    }
  }
  return by_word;
}

double rms_distance(const Sequence& a, const Sequence& b) {
  return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
}

// The voices' offset dominates the plain distance; after the projection the word does, and
// the kept direction is the one feature 0 spans.
TEST(TemplateProjection, WeighsWhatTellsTheWordsApartAboveWhatTheVoicesDifferIn) {
  const auto by_word = two_words_in_many_voices(40);
  const auto projection = TemplateProjection::fit(by_word, 3, 0.0);
  EXPECT_EQ(projection.input_columns(), 3);
  EXPECT_EQ(projection.output_columns(), 3);
  // The same word in two voices against two words in one voice.
  const Sequence& a0 = by_word[0][0];
  const Sequence& b0 = by_word[0][1];
  const Sequence& a1 = by_word[1][0];
  EXPECT_GT(rms_distance(a0, b0), rms_distance(a0, a1));
  EXPECT_LT(rms_distance(projection.apply(a0), projection.apply(b0)),
            rms_distance(projection.apply(a0), projection.apply(a1)));

  const auto one = TemplateProjection::fit(by_word, 1, 0.0);
  const Sequence heard = one.apply(Sequence::Identity(3, 3));  // each feature's weight
  EXPECT_GT(std::abs(heard(0, 0)), 20 * std::abs(heard(1, 0)));
  EXPECT_EQ(one.apply(a0).cols(), 1);
}

// Within every (word, step) class the projected features spread by about 1 in each direction.
TEST(TemplateProjection, LeavesAUnitSpreadWithinTheClasses) {
  const auto by_word = two_words_in_many_voices(200);
  const auto projection = TemplateProjection::fit(by_word, 3, 0.0);
  Eigen::MatrixXd within = Eigen::MatrixXd::Zero(3, 3);
  double samples = 0;
  for (const auto& utterances : by_word) {
    Sequence mean = Sequence::Zero(4, 3);
    for (const Sequence& u : utterances) mean += projection.apply(u);
    mean /= static_cast<double>(utterances.size());
    for (const Sequence& u : utterances) {
      const Sequence centred = projection.apply(u) - mean;
      within += centred.transpose() * centred;
      samples += 4;
    }
  }
  within /= samples;
  EXPECT_TRUE(within.isApprox(Eigen::MatrixXd::Identity(3, 3), 1e-3)) << within;
}

TEST(TemplateProjection, KeepsItsMapThroughSaveAndLoad) {
  const auto by_word = two_words_in_many_voices(20);
  const auto projection = TemplateProjection::fit(by_word, 2, 0.01);
  cubsim::StateWriter out("speech.model", 12);
  projection.save(out);
  TemplateProjection{}.save(out);
  cubsim::StateReader in(out.bytes(), "speech.model", 12, 12);
  const auto loaded = TemplateProjection::load(in);
  EXPECT_EQ(loaded.apply(by_word[1][3]), projection.apply(by_word[1][3]));
  EXPECT_TRUE(TemplateProjection::load(in).empty());
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(TemplateProjection{}.apply(by_word[0][0]), by_word[0][0]);
}

TEST(TemplateProjection, RefusesWhatItCannotFit) {
  auto by_word = two_words_in_many_voices(5);
  EXPECT_THROW(TemplateProjection::fit(by_word, 0, 0.01), std::invalid_argument);
  EXPECT_THROW(TemplateProjection::fit(by_word, 4, 0.01), std::invalid_argument);
  EXPECT_THROW(TemplateProjection::fit(by_word, 2, -0.1), std::invalid_argument);
  EXPECT_THROW(TemplateProjection::fit(by_word, 2, 1.5), std::invalid_argument);
  EXPECT_THROW(TemplateProjection::fit({by_word[0]}, 2, 0.01), std::invalid_argument);
  auto mixed = by_word;
  mixed[1].push_back(Sequence::Zero(5, 3));
  EXPECT_THROW(TemplateProjection::fit(mixed, 2, 0.01), std::invalid_argument);
  auto missing = by_word;
  missing[1].clear();
  EXPECT_THROW(TemplateProjection::fit(missing, 2, 0.01), std::invalid_argument);
  std::vector<std::vector<Sequence>> silent(2, std::vector<Sequence>(3, Sequence::Zero(4, 3)));
  EXPECT_THROW(TemplateProjection::fit(silent, 2, 0.01), std::invalid_argument);
  const auto projection = TemplateProjection::fit(by_word, 2, 0.01);
  EXPECT_THROW(projection.apply(Sequence::Zero(4, 2)), std::invalid_argument);
}

TEST(TemplateProjection, OverLabelledRowsIsTheSameAnalysisAsOverTheWordsSteps) {
  const auto by_word = two_words_in_many_voices(20);
  Eigen::MatrixXd rows(2 * 20 * 4, 3);
  std::vector<int> labels;
  Eigen::Index next = 0;
  for (int w = 0; w < 2; ++w)
    for (const Sequence& u : by_word[static_cast<size_t>(w)])
      for (Eigen::Index t = 0; t < 4; ++t, ++next) {
        rows.row(next) = u.row(t);
        labels.push_back(w * 4 + static_cast<int>(t));
      }
  const auto by_steps = TemplateProjection::fit(by_word, 2, 0.01);
  const auto by_labels = TemplateProjection::fit_labelled(rows, labels, 8, 2, 0.01);
  const Sequence probe = by_word[1][3];
  EXPECT_TRUE(by_steps.apply(probe).isApprox(by_labels.apply(probe), 1e-5));
}

TEST(TemplateProjection, OverSoundClassesKeepsWhatTellsTheSoundsApart) {
  // Three sounds (feature 0 at 0, 1 or 2) in many voices (feature 1, a large offset): the first
  // direction follows the sounds, whatever word they were said in.
  std::mt19937 rng(3);
  std::normal_distribution<double> voice(0.0, 3.0), noise(0.0, 0.1);
  Eigen::MatrixXd rows(300, 2);
  std::vector<int> labels;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    const int sound = static_cast<int>(i % 3);
    rows.row(i) << sound + noise(rng), voice(rng);
    labels.push_back(sound);
  }
  const auto projection = TemplateProjection::fit_labelled(rows, labels, 3, 1, 0.01);
  Sequence two_sounds(2, 2);
  two_sounds << 0, 5, 2, -5;  // sounds 0 and 2 said by voices far apart
  const Sequence mapped = projection.apply(two_sounds);
  Sequence one_sound(2, 2);
  one_sound << 1, 5, 1, -5;  // sound 1 in the same two voices
  const Sequence same = projection.apply(one_sound);
  EXPECT_GT(std::abs(mapped(0, 0) - mapped(1, 0)), 20 * std::abs(same(0, 0) - same(1, 0)));
}

TEST(TemplateProjection, RefusesLabelsItCannotUse) {
  Eigen::MatrixXd rows = Eigen::MatrixXd::Random(6, 2);
  EXPECT_THROW(TemplateProjection::fit_labelled(rows, {0, 1, 0, 1, 0}, 2, 1, 0.01),
               std::invalid_argument);  // a label short
  EXPECT_THROW(TemplateProjection::fit_labelled(rows, {0, 1, 0, 1, 0, 2}, 2, 1, 0.01),
               std::invalid_argument);  // out of range
  EXPECT_THROW(TemplateProjection::fit_labelled(rows, {0, 1, 0, 1, 0, -1}, 2, 1, 0.01),
               std::invalid_argument);
  EXPECT_THROW(TemplateProjection::fit_labelled(rows, {1, 1, 1, 1, 1, 1}, 3, 1, 0.01),
               std::invalid_argument);  // one class
  EXPECT_THROW(TemplateProjection::fit_labelled(rows, {0, 1, 0, 1, 0, 1}, 2, 3, 0.01),
               std::invalid_argument);  // more directions than features
  EXPECT_NO_THROW(TemplateProjection::fit_labelled(rows, {0, 1, 0, 1, 0, 1}, 2, 1, 0.01));
}

TEST(TemplateProjection, RefusesAnImplausibleStoredMap) {
  const auto stored = [](int32_t rows, int32_t cols, std::vector<float> values) {
    cubsim::StateWriter out("speech.model", 12);
    out.put(rows);
    out.put(cols);
    out.put(values);
    return out.bytes();
  };
  for (const auto& bytes :
       {stored(3, 2, {1, 2, 3}), stored(2, 3, {1, 2, 3, 4, 5, 6}), stored(-1, 1, {}),
        stored(1, 1, {std::numeric_limits<float>::quiet_NaN()})}) {
    cubsim::StateReader in(bytes, "speech.model", 12, 12);
    EXPECT_THROW(TemplateProjection::load(in), std::runtime_error);
  }
}

}  // namespace
