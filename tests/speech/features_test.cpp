#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <speech/corpus.hpp>
#include <speech/spectral_bands.hpp>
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

Eigen::Index loudest_band(const cubsim::speech::SpectralBands& bands, double hz) {
  cubsim::speech::SpectrumAnalyser analyser(1024);
  const auto samples = sine(hz, 1024);
  Eigen::Index peak = 0;
  bands.features(analyser.magnitudes(samples.data())).maxCoeff(&peak);
  return peak;
}

TEST(SpectralBands, AWarpHearsAToneWhereTheUnwarpedBandsHearItsScaledFrequency) {
  using cubsim::speech::BandLayout;
  const cubsim::speech::SpectralBands plain(24, 1024, 8000);
  const cubsim::speech::SpectralBands warped(24, 1024, 8000, 100, 3800, BandLayout{.warp = 1.12});
  for (const double hz : {500.0, 900.0, 1500.0, 2200.0}) {
    EXPECT_EQ(loudest_band(warped, hz), loudest_band(plain, hz * 1.12)) << hz << " Hz";
    EXPECT_LT(loudest_band(plain, hz), loudest_band(warped, hz)) << hz << " Hz";
  }
}

TEST(SpectralBands, BarkBandsAreOrderedAndLogCompressionIsOptional) {
  using cubsim::speech::BandLayout;
  using cubsim::speech::BandScale;
  const cubsim::speech::SpectralBands bark(24, 1024, 8000, 100, 3800,
                                           BandLayout{.scale = BandScale::Bark});
  Eigen::Index previous = -1;
  for (const double hz : {200.0, 600.0, 1200.0, 2000.0, 3200.0}) {
    EXPECT_GT(loudest_band(bark, hz), previous) << hz << " Hz";
    previous = loudest_band(bark, hz);
  }
  // Without the log a tone's band towers over the rest: its standardised value is near the
  // largest a 24-band vector can have, sqrt(23).
  const cubsim::speech::SpectralBands linear(24, 1024, 8000, 100, 3800,
                                             BandLayout{.log_compressed = false});
  cubsim::speech::SpectrumAnalyser analyser(1024);
  const auto samples = sine(1000, 1024);
  EXPECT_GT(linear.features(analyser.magnitudes(samples.data())).maxCoeff(), 3.5);
}

TEST(SpectralBands, BadScalesAndWarpsAreRefusedByName) {
  EXPECT_THROW(cubsim::speech::band_scale_from_name("erb"), std::invalid_argument);
  EXPECT_THROW(cubsim::speech::SpectralBands(24, 1024, 8000, 100, 3800, {.warp = 1.5}),
               std::invalid_argument);
  cubsim::speech::FeatureConfig config;
  config.warps = {1.0, 0.5};
  EXPECT_THROW(cubsim::speech::FeatureExtractor{config}, std::invalid_argument);
}

TEST(Features, TheWarpThatFitsTheTrainedPatternsBestIsChosen) {
  // "Training" heard a 1,100 Hz tone; a speaker whose tone is at 1,000 Hz is heard best with
  // the warp 1.1, which moves it onto the trained bands.
  std::vector<float> clip(8000, 0.0f);
  const auto trained_tone = sine(1100, 4000), new_tone = sine(1000, 4000);
  std::copy(trained_tone.begin(), trained_tone.end(), clip.begin() + 2000);
  cubsim::speech::FeatureConfig config;
  config.utterance_normalised = false;
  cubsim::speech::FeatureExtractor plain(config);
  const Eigen::MatrixXd reference = *plain.temporal_patterns(clip);
  config.warps = {0.9, 0.95, 1.0, 1.05, 1.1, 1.15};
  cubsim::speech::FeatureExtractor warping(config);
  std::copy(new_tone.begin(), new_tone.end(), clip.begin() + 2000);
  ASSERT_TRUE(warping.temporal_patterns(clip));
  EXPECT_EQ(warping.last_warp(), 1.0);  // no criterion: the neutral warp
  warping.choose_warp_by(
      [&](const Eigen::MatrixXd& patterns) { return (patterns - reference).squaredNorm(); });
  ASSERT_TRUE(warping.temporal_patterns(clip));
  EXPECT_EQ(warping.last_warp(), 1.1);
}

// Beyond the thesis (model file version 10): template cepstra follow the bands the SOM hears,
// which stay exactly as without them. They are the orthonormal DCT of the band log energies,
// less their mean over the utterance, so c0 follows the loudness the standardised bands drop.
TEST(Features, TemplateCepstraFollowTheBandsAndKeepTheLoudness) {
  std::vector<float> clip(8000, 0.0f);
  const auto tone = sine(700, 4000);
  for (size_t i = 0; i < tone.size(); ++i)  // loud first half, 10 dB quieter second half
    clip[2000 + i] = tone[i] * (i < tone.size() / 2 ? 1.0f : std::sqrt(0.1f));
  cubsim::speech::FeatureConfig config;
  cubsim::speech::FeatureExtractor plain(config);
  config.template_cepstra = 13;
  cubsim::speech::FeatureExtractor with_cepstra(config);
  const Eigen::MatrixXd bands = *plain.temporal_patterns(clip);
  const Eigen::MatrixXd all = *with_cepstra.temporal_patterns(clip);
  ASSERT_EQ(all.cols(), config.bands + 13);
  EXPECT_EQ(cubsim::speech::som_part(all, config.bands), bands);
  const Eigen::MatrixXd cepstra = cubsim::speech::cepstra_part(all, config.bands);
  EXPECT_LT(cepstra.colwise().mean().cwiseAbs().maxCoeff(), 1e-9);
  // c0 is sqrt(bands) times the mean log energy: 10 dB is ln(10) in power.
  const double step = std::log(10.0) * std::sqrt(double(config.bands));
  EXPECT_NEAR(cepstra(2, 0) - cepstra(17, 0), step, 0.1 * step);

  config.template_energy_weight = 2;
  cubsim::speech::FeatureExtractor weighted(config);
  const Eigen::MatrixXd heavier =
      cubsim::speech::cepstra_part(*weighted.temporal_patterns(clip), config.bands);
  EXPECT_TRUE(heavier.col(0).isApprox(2 * cepstra.col(0)));
  EXPECT_EQ(heavier.rightCols(12), cepstra.rightCols(12));

  config.template_cepstra = 25;  // more than the 24 bands
  EXPECT_THROW(cubsim::speech::FeatureExtractor{config}, std::invalid_argument);
  config.template_cepstra = 13;
  config.template_energy_weight = 0;
  EXPECT_THROW(cubsim::speech::FeatureExtractor{config}, std::invalid_argument);
}

TEST(Features, DeltaCoefficientsAreTheSlopeOfALineAndRepeatTheEnds) {
  Eigen::MatrixXd rows(6, 2);
  for (int t = 0; t < 6; ++t) rows.row(t) << 3.0 * t, 5.0;  // a line and a constant
  const Eigen::MatrixXd deltas = cubsim::speech::delta_coefficients(rows);
  for (int t = 2; t < 4; ++t) EXPECT_NEAR(deltas(t, 0), 3.0, 1e-12) << t;
  EXPECT_NEAR(deltas(0, 0), (3.0 + 2 * 6.0) / 10, 1e-12);  // x_-1 = x_-2 = x_0
  EXPECT_NEAR(deltas(5, 0), (3.0 + 2 * 6.0) / 10, 1e-12);
  EXPECT_EQ(deltas.col(1), Eigen::VectorXd::Zero(6));
}

TEST(Features, DeltaCepstraFollowTheCepstraTimesTheirWeight) {
  std::vector<float> clip(8000, 0.0f);
  const auto tone = sine(700, 4000);
  for (size_t i = 0; i < tone.size(); ++i)  // rising loudness: c0 climbs, its delta is positive
    clip[2000 + i] = tone[i] * static_cast<float>(0.1 + 0.9 * double(i) / double(tone.size()));
  cubsim::speech::FeatureConfig config;
  config.template_cepstra = 13;
  cubsim::speech::FeatureExtractor statics(config);
  config.template_delta_weight = 2;
  cubsim::speech::FeatureExtractor with_deltas(config);
  const Eigen::MatrixXd plain = *statics.temporal_patterns(clip);
  const Eigen::MatrixXd all = *with_deltas.temporal_patterns(clip);
  ASSERT_EQ(config.template_columns(), 26);
  ASSERT_EQ(all.cols(), config.bands + 26);
  EXPECT_EQ(all.leftCols(config.bands + 13), plain);
  const Eigen::MatrixXd cepstra = cubsim::speech::cepstra_part(plain, config.bands);
  EXPECT_TRUE(all.rightCols(13).isApprox(2 * cubsim::speech::delta_coefficients(cepstra)));
  // Away from the onset and offset clicks, which fill every band for a pattern or two.
  EXPECT_GT(all.rightCols(13).col(0).segment(4, 12).minCoeff(), 0);

  config.template_delta_weight = -1;
  EXPECT_THROW(cubsim::speech::FeatureExtractor{config}, std::invalid_argument);
  config.template_delta_weight = 1;
  config.template_cepstra = 0;  // deltas of no cepstra
  EXPECT_THROW(cubsim::speech::FeatureExtractor{config}, std::invalid_argument);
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

TEST(Corpus, AMixedAccentIsMadeOfTwoDifferentAccents) {
  using cubsim::speech::accent_components;
  const auto voice = cubsim::speech::parse_voice("en-gb-scotland~en-gb-x-rp+m1-s140-p40");
  EXPECT_EQ(voice.accent, "en-gb-scotland~en-gb-x-rp");
  EXPECT_TRUE(cubsim::speech::is_mixed_accent(voice.accent));
  EXPECT_FALSE(cubsim::speech::is_mixed_accent("en-gb-scotland"));
  EXPECT_EQ(accent_components(voice.accent),
            (std::vector<std::string>{"en-gb-scotland", "en-gb-x-rp"}));
  EXPECT_EQ(accent_components("en-us"), std::vector<std::string>{"en-us"});
  for (const char* bad : {"~en-us", "en-gb~", "en-gb~en-gb", "en-gb~en-us~en-gb-x-rp"}) {
    EXPECT_THROW(accent_components(bad), std::invalid_argument) << bad;
    EXPECT_THROW(cubsim::speech::parse_voice(std::string(bad) + "+m1-s140-p40"),
                 std::invalid_argument)
        << bad;
  }
}

TEST(Vocabulary, TheThesisTablesHaveTheirSizes) {
  EXPECT_EQ(cubsim::speech::vocabulary("words").labels.size(), 20u);
  EXPECT_EQ(cubsim::speech::vocabulary("phrases").labels.size(), 13u);
  EXPECT_EQ(cubsim::speech::vocabulary("commands").labels.size(), 28u);
  EXPECT_THROW(cubsim::speech::vocabulary("numbers"), std::invalid_argument);
}

}  // namespace
