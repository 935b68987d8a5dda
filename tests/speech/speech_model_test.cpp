#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cubsim/nn/model_file.hpp>
#include <limits>
#include <numbers>
#include <set>
#include <speech/speech_evaluation.hpp>
#include <speech/speech_trainer.hpp>
#include <sstream>

namespace {

using cubsim::speech::LabelledPatterns;

// A "word": a tone gliding from f0 to f1 over 0.5 s, in silence; `shift` varies the speaker.
std::vector<float> glide(double f0, double f1, double shift) {
  std::vector<float> clip(8000, 0.0f);
  double phase = 0;
  for (int i = 0; i < 4000; ++i) {
    const double hz = shift * (f0 + (f1 - f0) * i / 4000.0);
    phase += 2 * std::numbers::pi * hz / 8000;
    clip[static_cast<size_t>(2000 + i)] = static_cast<float>(0.4 * std::sin(phase));
  }
  return clip;
}

const std::vector<std::string> kLabels = {"rise", "fall", "flat"};

std::vector<float> word(const std::string& label, double shift) {
  if (label == "rise") return glide(300, 2500, shift);
  if (label == "fall") return glide(2500, 300, shift);
  return glide(1200, 1200, shift);
}

// Whether the label is right is the open problem of docs/speech.md; here: learning lowers the
// error and a reloaded model answers exactly as the trained one.
TEST(SpeechModel, LearnsGlidesAndAnswersTheSameAfterReloading) {
  cubsim::speech::FeatureExtractor extractor({});
  std::vector<LabelledPatterns> training;
  for (double shift : {0.9, 1.0, 1.1})
    for (const auto& label : kLabels)
      training.push_back({label, *extractor.temporal_patterns(word(label, shift)), ""});
  cubsim::speech::TrainingSettings settings;
  settings.epochs = 400;
  settings.som_cycles = 20;
  settings.pb_rate = 1;
  cubsim::nn::Rng rng(5);
  const auto trained =
      cubsim::speech::train_speech_model(training, kLabels, extractor.config(), settings, rng);
  EXPECT_LT(trained.record.epoch_error.back(), trained.record.epoch_error.front());
  EXPECT_GT(trained.record.som_feature_performance, 0.5);

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_glides.speech-model";
  cubsim::nn::save_model(path, trained.model);
  const auto loaded = cubsim::nn::load_model<cubsim::speech::SpeechModel>(path);
  for (double shift : {0.9, 1.0, 1.1})
    for (const auto& label : kLabels) {
      const auto patterns = extractor.temporal_patterns(word(label, shift));
      const auto original = trained.model.recognise(patterns);
      const auto reloaded = loaded.recognise(patterns);
      EXPECT_EQ(reloaded.label, original.label);
      EXPECT_DOUBLE_EQ(reloaded.prediction_error, original.prediction_error);
    }
  // Silence and steady noise are no word at all.
  EXPECT_TRUE(
      loaded.recognise(extractor.temporal_patterns(std::vector<float>(8000, 0.0f))).rejected);
}

std::vector<LabelledPatterns> two_speaker_groups(cubsim::speech::FeatureExtractor& extractor) {
  std::vector<LabelledPatterns> training;
  for (double shift : {0.85, 0.9, 1.1, 1.15})
    for (const auto& label : kLabels)
      training.push_back(
          {label, *extractor.temporal_patterns(word(label, shift)), shift < 1 ? "low" : "high"});
  return training;
}

// The three words trained briefly on the two speaker groups (10 SOM cycles per word).
cubsim::speech::TrainedSpeech brief_model(cubsim::speech::FeatureExtractor& extractor, int epochs,
                                          double template_margin, uint64_t seed) {
  cubsim::speech::TrainingSettings settings;
  settings.epochs = epochs;
  settings.som_cycles = 10;
  settings.template_margin = template_margin;
  cubsim::nn::Rng rng(seed);
  return cubsim::speech::train_speech_model(two_speaker_groups(extractor), kLabels,
                                            extractor.config(), settings, rng);
}

// One PB per word and voice group: 3 words x 2 groups give 6 prototypes, and /speech/pb's
// word PBs stay one per word; templates and prototypes survive saving.
TEST(SpeechModel, KeepsOnePrototypePerWordAndGroupAndItsTemplatesWhenReloaded) {
  cubsim::speech::FeatureConfig features;
  features.analysis_window = 512;
  cubsim::speech::FeatureExtractor extractor(features);
  const auto trained = brief_model(extractor, 200, 1.5, 3);
  ASSERT_EQ(trained.model.prototypes().size(), 6u);
  ASSERT_EQ(trained.model.word_pbs().size(), 3u);
  ASSERT_FALSE(trained.model.templates().empty());
  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_groups.speech-model";
  cubsim::nn::save_model(path, trained.model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.prototypes().size(), 6u);
  EXPECT_EQ(loaded.features().analysis_window, 512);
  for (const auto& label : kLabels) {
    const auto patterns = extractor.temporal_patterns(word(label, 1.0));
    const auto original = trained.model.recognise(patterns);
    const auto reloaded = loaded.recognise(patterns);
    EXPECT_EQ(reloaded.label, original.label);
    EXPECT_DOUBLE_EQ(reloaded.template_distance, original.template_distance);
    EXPECT_EQ(reloaded.rejected, original.rejected);
  }
}

// A tone sweeping from 300 Hz up to 2.5 kHz and down again over 0.5 s, none of the words.
std::vector<float> up_and_down_sweep() {
  std::vector<float> sound(8000, 0.0f);
  double phase = 0;
  for (int i = 0; i < 4000; ++i) {
    const double hz = 300 + 2200 * (1 - std::abs(i - 2000) / 2000.0);
    phase += 2 * std::numbers::pi * hz / 8000;
    sound[static_cast<size_t>(2000 + i)] = static_cast<float>(0.4 * std::sin(phase));
  }
  return sound;
}

// A model of the three words trained briefly (100 epochs, 10 SOM cycles per word), with the
// template test at its plain reach: what the recognition-rule tests start from.
cubsim::speech::TrainedSpeech quick_model(cubsim::speech::FeatureExtractor& extractor,
                                          uint64_t seed = 4) {
  return brief_model(extractor, 100, 1.0, seed);
}

// The template test: a word's own sound lies within its reach, a sweep up and down again,
// which is none of the three words, lies far outside the reach of whichever word is chosen.
TEST(TrajectoryTemplates, RejectsATrajectoryUnlikeTheChosenWord) {
  cubsim::speech::FeatureExtractor extractor({});
  const auto trained = quick_model(extractor);
  const auto own = trained.model.recognise(extractor.temporal_patterns(word("rise", 1.0)));
  EXPECT_LE(own.template_distance, 1.0) << own.label;
  const std::vector<float> up_and_down = up_and_down_sweep();
  const auto other = trained.model.recognise(extractor.temporal_patterns(up_and_down));
  EXPECT_GT(other.template_distance, 1.0) << other.label;
  EXPECT_TRUE(other.rejected);
}

// Beyond the thesis: the word chosen by prediction error plus the template distance, and one
// rejection threshold on that sum, a quantile of the training utterances' own sums.
TEST(SpeechModel, ChoosesByErrorAndTemplateDistanceAndRejectsAboveTheTrainingQuantile) {
  cubsim::speech::FeatureExtractor extractor({});
  const auto training = two_speaker_groups(extractor);
  auto model = quick_model(extractor).model;
  std::vector<Eigen::MatrixXd> known;
  for (const auto& u : training) known.push_back(u.patterns);
  model.recognition().template_weight = 1e6;  // the template distance alone decides
  model.recognition().combined_rejection =
      cubsim::speech::combined_score_quantile(model, known, 1.0);
  for (const auto& label : kLabels) {
    const auto patterns = extractor.temporal_patterns(word(label, 1.0));
    const auto scores = model.word_scores(*patterns);
    const auto nearest = std::min_element(scores.begin(), scores.end(), [](auto& a, auto& b) {
      return a.template_distance < b.template_distance;
    });
    const auto heard = model.recognise(patterns);
    EXPECT_EQ(heard.label, kLabels[static_cast<size_t>(nearest - scores.begin())]);
    EXPECT_EQ(heard.label, label);
  }
  // Every training utterance lies within the threshold of quantile 1; a sweep up and down
  // again, none of the words, does not.
  for (const auto& u : training) EXPECT_FALSE(model.recognise_patterns(u.patterns).rejected);
  const std::vector<float> up_and_down = up_and_down_sweep();
  EXPECT_TRUE(model.recognise(extractor.temporal_patterns(up_and_down)).rejected);

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_weighted.speech-model";
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.recognition().template_weight, 1e6);
  EXPECT_EQ(loaded.recognition().combined_rejection, model.recognition().combined_rejection);
  // A version-4 file (the enactive model before the combined rule) still loads, with the
  // thesis's rule: the prediction error alone.
  const auto old =
      cubsim::speech::load_speech_model(std::filesystem::path(CUBSIM_SOURCE_DIR) /
                                        "tests/speech/data/enactive_commands_v4.speech-model");
  EXPECT_EQ(old.recognition().template_weight, 0.0);
  EXPECT_EQ(old.recognition().combined_rejection, 0.0);
  EXPECT_EQ(old.labels().size(), 28u);
}

// Beyond the thesis: the time-warped distance pairs a trajectory with the same one said a step
// later (a slower voice) at no cost, where the position-by-position distance does not; band 0
// is the position-by-position distance itself.
TEST(TrajectoryTemplates, TimeWarpedDistanceToleratesAVoiceAStepLater) {
  cubsim::nn::Sequence word(20, 2), later(20, 2);
  for (int t = 0; t < 20; ++t) {
    word(t, 0) = 0.1 + 0.04 * t, word(t, 1) = 0.5 + 0.3 * std::sin(t / 3.0);
    const int s = std::max(t - 1, 0);
    later(t, 0) = 0.1 + 0.04 * s, later(t, 1) = 0.5 + 0.3 * std::sin(s / 3.0);
  }
  using cubsim::speech::trajectory_distance;
  const double rms = std::sqrt((word - later).squaredNorm() / 40.0);
  EXPECT_NEAR(trajectory_distance(word, later, 0), rms, 1e-12);
  EXPECT_GT(rms, 0.02);
  // One step off the diagonal: only the last point, repeated, is paired with itself twice.
  EXPECT_LT(trajectory_distance(word, later, 1), 0.5 * rms);
  EXPECT_LE(trajectory_distance(word, later, 3), trajectory_distance(word, later, 1));
  EXPECT_EQ(trajectory_distance(word, word, 2), 0.0);
  EXPECT_TRUE(std::isinf(trajectory_distance(word, cubsim::nn::Sequence(20, 3), 2)));

  // Templates with the warped distance and three neighbours keep them when reloaded, and a
  // word's reach is measured leaving each group's own mean out.
  std::vector<std::vector<std::vector<cubsim::nn::Sequence>>> groups(2);
  for (int g = 0; g < 4; ++g) {
    groups[0].push_back({word.array() + 0.03 * g});
    groups[1].push_back({(1.0 - word.array()) + 0.03 * g});
  }
  const auto templates = cubsim::speech::TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, {2, 3});
  EXPECT_EQ(templates.means(), 8u);
  EXPECT_LT(templates.relative_distance(later, 0), 1.0);
  EXPECT_GT(templates.relative_distance(later, 1), 3.0);
  cubsim::StateWriter out(cubsim::speech::SpeechModel::kKind,
                          cubsim::speech::SpeechModel::kVersion);
  templates.save(out);
  cubsim::StateReader in(out.bytes(), cubsim::speech::SpeechModel::kKind, 1,
                         cubsim::speech::SpeechModel::kVersion);
  const auto loaded = cubsim::speech::TrajectoryTemplates::load(in);
  EXPECT_EQ(loaded.metric().band, 2);
  EXPECT_EQ(loaded.metric().neighbours, 3);
  EXPECT_DOUBLE_EQ(loaded.relative_distance(later, 0), templates.relative_distance(later, 0));
  EXPECT_THROW(cubsim::speech::TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, {-1, 1}),
               std::invalid_argument);
}

// Beyond the thesis: with a shared reach a word's relative distance is its absolute distance
// over one reach for all words, so the nearest template wins; with each word's own reach a
// word whose voices lie far apart looks near to everything.
TEST(TrajectoryTemplates, ASharedReachLetsTheNearestTemplateWin) {
  const auto constant = [](double v) { return cubsim::nn::Sequence::Constant(20, 1, v); };
  std::vector<std::vector<std::vector<cubsim::nn::Sequence>>> groups(2);
  for (int g = 0; g < 4; ++g) {
    groups[0].push_back({constant(0.01 * g)});       // voices close together
    groups[1].push_back({constant(1.0 + 0.3 * g)});  // voices far apart
  }
  using cubsim::speech::TrajectoryTemplates;
  const auto own = TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, {0, 1});
  cubsim::speech::TemplateMetric shared_metric{0, 1};
  shared_metric.shared_reach = true;
  const auto shared = TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, shared_metric);
  const auto heard = constant(0.5);  // 0.47 from word 0's nearest voice, 0.5 from word 1's
  EXPECT_GT(own.relative_distance(heard, 0), own.relative_distance(heard, 1));
  EXPECT_LT(shared.relative_distance(heard, 0), shared.relative_distance(heard, 1));
  EXPECT_NEAR(shared.relative_distance(heard, 0) / shared.relative_distance(heard, 1), 0.47 / 0.5,
              1e-6);
}

// Beyond the sixteenth round: with a step cap, a word said with one sound of its own (a few
// steps far from every template) stays nearer its word than a word unlike it at every step,
// which uncapped lies nearer; the cap's distance is the analytic one, and it survives a reload.
TEST(TrajectoryTemplates, AStepCapKeepsAWordWithOneSoundOfItsOwnNearItsWord) {
  const auto constant = [](double v) { return cubsim::nn::Sequence::Constant(20, 2, v); };
  cubsim::nn::Sequence own_sound = constant(0.0);
  own_sound.bottomRows(3).setConstant(4.0);           // its last 3 of 20 steps, 4 from the word's
  const cubsim::nn::Sequence unlike = constant(1.0);  // 1 from the word's at every step
  using cubsim::speech::trajectory_distance;
  const cubsim::nn::Sequence word = constant(0.0);
  // Uncapped: sqrt(3 * 2 * 16 / 40) = 1.55 against 1.
  EXPECT_NEAR(trajectory_distance(own_sound, word, 0), std::sqrt(96.0 / 40.0), 1e-12);
  EXPECT_GT(trajectory_distance(own_sound, word, 0), trajectory_distance(unlike, word, 0));
  // Capped at 1.5 per value: sqrt(3 * 2 * 2.25 / 40) = 0.58; the unlike word is not capped.
  for (const int band : {0, 2}) {
    EXPECT_NEAR(trajectory_distance(own_sound, word, band, 1.5), std::sqrt(13.5 / 40.0), 1e-12);
    EXPECT_NEAR(trajectory_distance(unlike, word, band, 1.5), 1.0, 1e-12);
  }

  std::vector<std::vector<std::vector<cubsim::nn::Sequence>>> groups(2);
  for (int g = 0; g < 4; ++g) {
    groups[0].push_back({constant(0.01 * g)});
    groups[1].push_back({constant(0.9 + 0.01 * g)});  // uncapped nearer the heard word
  }
  cubsim::speech::TemplateMetric capped{2, 1};
  capped.shared_reach = true;
  capped.step_cap = 1.5;
  using cubsim::speech::TrajectoryTemplates;
  const auto templates = TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, capped);
  EXPECT_LT(templates.relative_distance(own_sound, 0), templates.relative_distance(own_sound, 1));
  capped.step_cap = 0;
  const auto uncapped = TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, capped);
  EXPECT_GT(uncapped.relative_distance(own_sound, 0), uncapped.relative_distance(own_sound, 1));

  cubsim::StateWriter out(cubsim::speech::SpeechModel::kKind,
                          cubsim::speech::SpeechModel::kVersion);
  templates.save(out);
  cubsim::StateReader in(out.bytes(), cubsim::speech::SpeechModel::kKind, 1,
                         cubsim::speech::SpeechModel::kVersion);
  const auto loaded = TrajectoryTemplates::load(in);
  EXPECT_EQ(loaded.metric().step_cap, 1.5);
  EXPECT_DOUBLE_EQ(loaded.relative_distance(own_sound, 0),
                   templates.relative_distance(own_sound, 0));
  for (const double bad :
       {-1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    capped.step_cap = bad;
    EXPECT_THROW(TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, capped), std::invalid_argument);
  }
}

// The model chooses by its templates alone (a huge template weight), fitted from `by_word`
// under these features with DTW band 1 and the nearest neighbour.
void hear_by_templates_alone(
    cubsim::speech::SpeechModel& model,
    const std::vector<std::vector<std::vector<cubsim::nn::Sequence>>>& by_word,
    cubsim::speech::TemplateFeatures features) {
  model.templates() =
      cubsim::speech::TrajectoryTemplates::fit_groups(by_word, 0.95, 1.0, {1, 1, features});
  model.recognition().template_weight = 1e6;
}

// The same, the templates of each word said by three voices (shifts 0.9, 1 and 1.1), one group.
void hear_three_voices_by_templates_alone(cubsim::speech::SpeechModel& model,
                                          cubsim::speech::FeatureExtractor& extractor,
                                          cubsim::speech::TemplateFeatures features) {
  std::vector<std::vector<std::vector<cubsim::nn::Sequence>>> by_word(kLabels.size());
  for (auto& groups : by_word) groups.resize(1);
  for (double shift : {0.9, 1.0, 1.1})
    for (size_t w = 0; w < kLabels.size(); ++w)
      by_word[w][0].push_back(
          model.template_input(*extractor.temporal_patterns(word(kLabels[w], shift)), features));
  hear_by_templates_alone(model, by_word, features);
}

// Fits the model's cepstral templates on three voices and checks that a fourth rendition of
// every word is heard right by them alone, comparing `columns` features; returns that
// rendition of "rise".
Eigen::MatrixXd hears_every_word_by_cepstral_templates(cubsim::speech::SpeechModel& model,
                                                       cubsim::speech::FeatureExtractor& extractor,
                                                       Eigen::Index columns) {
  hear_three_voices_by_templates_alone(model, extractor, cubsim::speech::TemplateFeatures::Cepstra);
  const auto rise = extractor.temporal_patterns(word("rise", 1.02));
  EXPECT_TRUE(rise);
  if (!rise) return {};
  EXPECT_EQ(model.template_input(*rise).cols(), columns);
  for (const auto& label : kLabels)
    EXPECT_EQ(model.recognise(extractor.temporal_patterns(word(label, 1.02))).label, label);
  return *rise;
}

// Beyond the thesis (file version 9): templates of the band patterns the SOM is fed instead of
// its 2-D trajectory. The templates then compare 24-band patterns, choose the word alone at a
// huge weight, and keep what they hold through a reload; a sweep unlike every word stays out
// of reach.
TEST(SpeechModel, ComparesTheBandPatternsWhenItsTemplatesHoldThem) {
  cubsim::speech::FeatureExtractor extractor({});
  const auto training = two_speaker_groups(extractor);
  auto model = quick_model(extractor).model;
  std::vector<std::vector<std::vector<cubsim::nn::Sequence>>> by_word(kLabels.size());
  for (auto& groups : by_word) groups.resize(2);
  for (const auto& u : training) {
    const auto w =
        static_cast<size_t>(std::find(kLabels.begin(), kLabels.end(), u.label) - kLabels.begin());
    by_word[w][u.group == "low" ? 0 : 1].push_back(u.patterns);
  }
  using cubsim::speech::TemplateFeatures;
  hear_by_templates_alone(model, by_word, TemplateFeatures::BandPatterns);
  const auto rise = extractor.temporal_patterns(word("rise", 1.0));
  ASSERT_TRUE(rise);
  EXPECT_EQ(model.template_input(*rise).cols(), extractor.config().bands);
  EXPECT_EQ(model.template_input(*rise).rows(), extractor.config().patterns);
  for (const auto& label : kLabels)
    EXPECT_EQ(model.recognise(extractor.temporal_patterns(word(label, 1.0))).label, label);
  const auto sweep = model.recognise(extractor.temporal_patterns(up_and_down_sweep()));
  EXPECT_GT(sweep.template_distance, 1.0) << sweep.label;

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_patterns.speech-model";
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.templates().metric().features, TemplateFeatures::BandPatterns);
  EXPECT_EQ(loaded.templates().metric().band, 1);
  const auto again = loaded.recognise(rise), before = model.recognise(rise);
  EXPECT_EQ(again.label, before.label);
  EXPECT_DOUBLE_EQ(again.template_distance, before.template_distance);
  // The SOM trajectory's templates, the only kind before version 9, stay the default.
  EXPECT_EQ(quick_model(extractor).model.templates().metric().features,
            TemplateFeatures::SomTrajectory);
  EXPECT_EQ(cubsim::speech::parse_template_features("patterns"), TemplateFeatures::BandPatterns);
  EXPECT_THROW(cubsim::speech::parse_template_features("spectra"), std::invalid_argument);
}

// Beyond the thesis (file version 10): templates of the template cepstra. The SOM and RNNPB
// hear the bands as before (the same prediction errors); the templates compare the cepstra,
// choose the word at a huge weight and survive a reload with the front end that makes them.
TEST(SpeechModel, ComparesTheCepstraWhenItsFrontEndAddsThem) {
  cubsim::speech::FeatureExtractor plain({});
  auto model = quick_model(plain).model;
  cubsim::speech::FeatureConfig config = model.features();
  config.template_cepstra = 13;
  config.template_energy_weight = 2;
  cubsim::speech::FeatureExtractor extractor(config);
  EXPECT_THROW(model.set_template_cepstra(30, 1), std::invalid_argument);
  model.set_template_cepstra(13, 2);
  using cubsim::speech::TemplateFeatures;
  hear_three_voices_by_templates_alone(model, extractor, TemplateFeatures::Cepstra);
  const auto rise = extractor.temporal_patterns(word("rise", 1.0));
  ASSERT_TRUE(rise);
  EXPECT_EQ(model.template_input(*rise).cols(), 13);
  const auto bands_only = plain.temporal_patterns(word("rise", 1.0));
  EXPECT_EQ(model.som_trajectory(*rise), model.som_trajectory(*bands_only));
  EXPECT_THROW(model.template_input(*bands_only), std::invalid_argument);
  for (const auto& label : kLabels)
    EXPECT_EQ(model.recognise(extractor.temporal_patterns(word(label, 1.0))).label, label);

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_cepstra.speech-model";
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.templates().metric().features, TemplateFeatures::Cepstra);
  EXPECT_EQ(loaded.features().template_cepstra, 13);
  EXPECT_EQ(loaded.features().template_energy_weight, 2);
  const auto again = loaded.recognise(rise), before = model.recognise(rise);
  EXPECT_EQ(again.label, before.label);
  EXPECT_DOUBLE_EQ(again.template_distance, before.template_distance);
  EXPECT_EQ(cubsim::speech::parse_template_features("cepstra"), TemplateFeatures::Cepstra);
  for (const auto features :
       {TemplateFeatures::SomTrajectory, TemplateFeatures::BandPatterns, TemplateFeatures::Cepstra})
    EXPECT_EQ(
        cubsim::speech::parse_template_features(cubsim::speech::template_features_name(features)),
        features);
}

// Beyond the thesis (file version 11): fillers are templates of other words, each its own, at
// the words' mean reach; replacing them drops the old ones, and a trajectory of another width
// is refused.
TEST(TrajectoryTemplates, MeasuresTheNearestFillerAtTheWordsMeanReach) {
  const auto constant = [](double v) { return cubsim::nn::Sequence::Constant(20, 1, v); };
  std::vector<std::vector<std::vector<cubsim::nn::Sequence>>> groups(2);
  for (int g = 0; g < 3; ++g) {
    groups[0].push_back({constant(0.1 * g)});
    groups[1].push_back({constant(2.0 + 0.1 * g)});
  }
  cubsim::speech::TemplateMetric metric{1, 1};
  metric.shared_reach = true;
  auto templates = cubsim::speech::TrajectoryTemplates::fit_groups(groups, 1.0, 1.0, metric);
  EXPECT_FALSE(templates.has_fillers());
  EXPECT_TRUE(std::isinf(templates.filler_distance(constant(1.0))));
  const size_t means = templates.means();
  templates.set_fillers({constant(1.0), constant(1.4)});
  ASSERT_TRUE(templates.has_fillers());
  EXPECT_EQ(templates.fillers(), 2u);
  EXPECT_EQ(templates.means(), means + 2);
  // The nearest filler, 0.1 away, over the reach every word shares.
  const double reach = 0.1 / templates.relative_distance(constant(0.3), 0);
  EXPECT_NEAR(templates.filler_distance(constant(1.1)), 0.1 / reach, 1e-6);
  EXPECT_NEAR(templates.filler_distance(constant(1.0)), 0.0, 1e-6);
  // The words' own distances are unchanged by the fillers.
  EXPECT_NEAR(templates.relative_distance(constant(1.1), 1), 0.9 / reach, 1e-6);
  templates.set_fillers({constant(3.0)});
  EXPECT_EQ(templates.fillers(), 1u);
  EXPECT_EQ(templates.means(), means + 1);
  EXPECT_NEAR(templates.filler_distance(constant(3.0)), 0.0, 1e-6);
  EXPECT_THROW(templates.set_fillers({cubsim::nn::Sequence::Constant(20, 2, 1.0)}),
               std::invalid_argument);
  templates.set_fillers({});
  EXPECT_FALSE(templates.has_fillers());
  EXPECT_EQ(templates.means(), means);
}

// With fillers and a filler rejection, an utterance nearer a filler than to the word it sounds
// most like is rejected; the fillers and the factor survive a reload, and a bad factor is
// refused.
TEST(SpeechModel, RejectsWhatLiesNearerAFillerAndKeepsTheFillersWhenReloaded) {
  cubsim::speech::FeatureExtractor extractor({});
  auto model = quick_model(extractor).model;
  hear_three_voices_by_templates_alone(model, extractor,
                                       cubsim::speech::TemplateFeatures::BandPatterns);
  // The filler: the sweep up and down, in two voices.
  std::vector<cubsim::nn::Sequence> fillers;
  for (double stretch : {0.95, 1.05}) {
    std::vector<float> sweep = up_and_down_sweep();
    auto patterns = extractor.temporal_patterns(sweep);
    ASSERT_TRUE(patterns);
    fillers.push_back(model.template_input(*patterns) * stretch);
  }
  model.templates().set_fillers(fillers);
  const auto sweep = extractor.temporal_patterns(up_and_down_sweep());
  const auto rise = extractor.temporal_patterns(word("rise", 1.05));
  model.recognition().combined_rejection = 1e9;  // no threshold: the fillers alone reject
  EXPECT_FALSE(model.recognise(sweep).rejected);
  model.recognition().filler_rejection = 1.0;
  const auto heard_sweep = model.recognise(sweep);
  EXPECT_TRUE(heard_sweep.rejected);
  EXPECT_TRUE(heard_sweep.rejected_by_filler);
  const auto heard_rise = model.recognise(rise);
  EXPECT_FALSE(heard_rise.rejected) << heard_rise.label;
  EXPECT_EQ(heard_rise.label, "rise");

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_fillers.speech-model";
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.templates().fillers(), 2u);
  EXPECT_DOUBLE_EQ(loaded.recognition().filler_rejection, 1.0);
  EXPECT_TRUE(loaded.recognise(sweep).rejected_by_filler);
  EXPECT_DOUBLE_EQ(loaded.templates().filler_distance(loaded.template_input(*rise)),
                   model.templates().filler_distance(model.template_input(*rise)));
  auto settings = model.recognition();
  settings.filler_rejection = -1;
  EXPECT_THROW(cubsim::speech::SpeechModel(model.features(), model.som(), model.rnnpb(),
                                           model.labels(), model.word_pbs(), settings),
               std::invalid_argument);
}

// Beyond the thesis (file version 14): delta cepstra after the cepstra. The templates compare
// both, the words are still heard by them alone, and a reload keeps the deltas' weight, so the
// reloaded model hears the same distances; a stored weight below 0 is refused.
TEST(SpeechModel, ComparesDeltaCepstraAndKeepsTheirWeightWhenReloaded) {
  cubsim::speech::FeatureConfig config;
  config.template_cepstra = 13;
  config.template_delta_weight = 2;
  cubsim::speech::FeatureExtractor extractor(config);
  cubsim::speech::FeatureExtractor plain({});
  auto model = quick_model(plain).model;
  EXPECT_THROW(model.set_template_cepstra(0, 1, 2), std::invalid_argument);
  model.set_template_cepstra(13, 1, 2);
  const auto rise = hears_every_word_by_cepstral_templates(model, extractor, 26);

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_deltas.speech-model";
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.features().template_delta_weight, 2);
  EXPECT_DOUBLE_EQ(loaded.recognise(rise).template_distance,
                   model.recognise(rise).template_distance);
  std::filesystem::remove(path);

  // The weight is the last value a model stores: stored as 3 it is read back, as -2 the model is
  // refused.
  using cubsim::speech::SpeechModel;
  cubsim::StateWriter out(SpeechModel::kKind, SpeechModel::kVersion);
  model.save(out);
  const auto stored_with = [&](double weight) {
    std::vector<uint8_t> bytes = out.bytes();
    std::memcpy(bytes.data() + bytes.size() - sizeof weight, &weight, sizeof weight);
    cubsim::StateReader in(bytes, SpeechModel::kKind, 1, SpeechModel::kVersion);
    return SpeechModel::load(in);
  };
  EXPECT_EQ(stored_with(3).features().template_delta_weight, 3);
  EXPECT_THROW(stored_with(-2), std::runtime_error);
}

// Beyond the thesis (file version 12): a template projection fitted on the training voices'
// cepstra. The templates then compare its directions, the words are still heard, and a reload
// keeps the map, so the reloaded model measures the same distances; a stored projection that
// does not fit the templates' features is refused.
TEST(SpeechModel, ComparesProjectedCepstraAndKeepsTheProjectionWhenReloaded) {
  cubsim::speech::FeatureConfig config;
  config.template_cepstra = 13;
  cubsim::speech::FeatureExtractor extractor(config);
  auto model = quick_model(extractor).model;
  model.set_template_cepstra(13, 1.0);
  using cubsim::speech::TemplateFeatures;
  std::vector<std::vector<cubsim::nn::Sequence>> inputs(kLabels.size());
  for (double shift : {0.9, 0.95, 1.0, 1.05, 1.1})
    for (size_t w = 0; w < kLabels.size(); ++w)
      inputs[w].push_back(model.template_input(
          *extractor.temporal_patterns(word(kLabels[w], shift)), TemplateFeatures::Cepstra));
  model.set_template_projection(cubsim::speech::TemplateProjection::fit(inputs, 4, 0.01));
  const auto rise = hears_every_word_by_cepstral_templates(model, extractor, 4);

  const auto path =
      std::filesystem::temp_directory_path() / "cubsim_speech_projection.speech-model";
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.template_projection().output_columns(), 4);
  EXPECT_EQ(loaded.template_input(rise), model.template_input(rise));
  EXPECT_DOUBLE_EQ(loaded.recognise(rise).template_distance,
                   model.recognise(rise).template_distance);

  // The same projection under templates of the 24 bands does not fit them.
  auto mismatched = model;
  mismatched.templates() = cubsim::speech::TrajectoryTemplates::fit_groups(
      {{{cubsim::nn::Sequence::Zero(20, 24)}}, {{cubsim::nn::Sequence::Ones(20, 24)}}}, 0.95, 1.0,
      {1, 1, TemplateFeatures::BandPatterns});
  cubsim::nn::save_model(path, mismatched);
  EXPECT_THROW(cubsim::speech::load_speech_model(path), cubsim::nn::ModelFileError);
  std::filesystem::remove(path);
}

// Beyond the thesis (file version 13): with a rejection verifier, it alone accepts or rejects,
// from the evidence of the chosen word's scores; the thresholds it replaces are left out, and the
// verifier is kept through a reload. Fitted here on the words themselves (accepted) against the
// sweep and shifted words of another voice (rejected).
TEST(SpeechModel, DecidesByItsRejectionVerifierAndKeepsItWhenReloaded) {
  cubsim::speech::FeatureExtractor extractor({});
  auto model = quick_model(extractor).model;
  hear_three_voices_by_templates_alone(model, extractor,
                                       cubsim::speech::TemplateFeatures::BandPatterns);
  const auto evidence = [&](const std::vector<float>& samples) {
    const auto patterns = extractor.temporal_patterns(samples);
    const auto scores = model.word_scores(*patterns);
    const auto best = static_cast<size_t>(
        std::min_element(scores.begin(), scores.end(),
                         [](auto& a, auto& b) { return a.combined(1e6) < b.combined(1e6); }) -
        scores.begin());
    return cubsim::speech::evidence_of(scores, 1e6, best, 1,
                                       std::numeric_limits<double>::infinity());
  };
  std::vector<cubsim::speech::RecognitionEvidence> accept, reject;
  for (double shift : {0.92, 0.97, 1.03, 1.08})
    for (const auto& label : kLabels) accept.push_back(evidence(word(label, shift)));
  reject.push_back(evidence(up_and_down_sweep()));
  for (double shift : {0.6, 0.65, 1.5, 1.6})
    for (const auto& label : kLabels) reject.push_back(evidence(word(label, shift)));
  auto& recognition = model.recognition();
  recognition.verifier = cubsim::speech::RejectionVerifier::fit(accept, reject);
  recognition.combined_rejection = 1e-9;  // would reject everything, were it asked
  recognition.confidence_rejection = 0.99;
  const auto own = extractor.temporal_patterns(word(kLabels[1], 1.0));
  const auto sweep = extractor.temporal_patterns(up_and_down_sweep());
  const auto heard = model.recognise(own);
  EXPECT_FALSE(heard.rejected);
  EXPECT_EQ(heard.label, kLabels[1]);
  EXPECT_GT(heard.confidence, 0.0);
  EXPECT_TRUE(model.recognise(sweep).rejected);

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_verifier.speech-model";
  cubsim::nn::save_model(path, model);
  auto loaded = cubsim::speech::load_speech_model(path);
  std::filesystem::remove(path);
  ASSERT_FALSE(loaded.recognition().verifier.empty());
  EXPECT_FALSE(loaded.recognise(own).rejected);
  EXPECT_TRUE(loaded.recognise(sweep).rejected);
  loaded.recognition().verifier.set_threshold(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(loaded.recognise(own).rejected);
}

// The fillers are other words than the vocabulary's and share no word with the words the
// evaluation tests rejection with, unless the vocabulary has that word too: otherwise the
// unknown words would be learned as fillers.
TEST(Vocabulary, FillersShareNoWordWithTheTestedUnknownWords) {
  const auto words_of = [](const std::string& label) {
    std::vector<std::string> words;
    std::istringstream in(label);
    for (std::string w; in >> w;) words.push_back(w);
    return words;
  };
  for (const std::string& name : cubsim::speech::vocabulary_names()) {
    const auto v = cubsim::speech::vocabulary(name);
    std::set<std::string> vocabulary_words, unknown_words;
    for (const auto& label : v.labels)
      for (const auto& w : words_of(label)) vocabulary_words.insert(w);
    for (const auto& label : v.out_of_vocabulary)
      for (const auto& w : words_of(label))
        if (!vocabulary_words.count(w)) unknown_words.insert(w);
    std::set<std::string> seen;
    for (const auto& filler : v.fillers) {
      EXPECT_TRUE(seen.insert(filler).second) << name << ": " << filler << " twice";
      EXPECT_EQ(std::count(v.labels.begin(), v.labels.end(), filler), 0) << filler;
      for (const auto& w : words_of(filler))
        EXPECT_EQ(unknown_words.count(w), 0u)
            << name << ": filler '" << filler << "' says '" << w << "' of an unknown word";
    }
  }
  EXPECT_GE(cubsim::speech::vocabulary("words").fillers.size(), 50u);
  EXPECT_GE(cubsim::speech::vocabulary("phrases").fillers.size(), 30u);
  EXPECT_TRUE(cubsim::speech::vocabulary("commands").fillers.empty());
}

// Beyond the thesis: an utterance whose best word is not clearly ahead of the runner-up is
// rejected; the confidence threshold is kept in the model file and refused outside [0, 1).
TEST(SpeechModel, RejectsWhenTheBestWordIsNotClearlyAheadAndKeepsTheThreshold) {
  cubsim::speech::FeatureExtractor extractor({});
  auto model = quick_model(extractor).model;
  const auto patterns = extractor.temporal_patterns(word("rise", 1.0));
  const auto heard = model.recognise(patterns);
  ASSERT_FALSE(heard.rejected);
  ASSERT_GT(heard.confidence, 0.0);
  model.recognition().confidence_rejection = std::min(0.999, heard.confidence + 1e-6);
  EXPECT_TRUE(model.recognise(patterns).rejected);
  model.recognition().confidence_rejection = heard.confidence * 0.5;
  EXPECT_FALSE(model.recognise(patterns).rejected);
  const auto path =
      std::filesystem::temp_directory_path() / "cubsim_speech_confidence.speech-model";
  cubsim::nn::save_model(path, model);
  EXPECT_DOUBLE_EQ(cubsim::speech::load_speech_model(path).recognition().confidence_rejection,
                   heard.confidence * 0.5);
  auto settings = model.recognition();
  settings.confidence_rejection = 1.0;
  EXPECT_THROW(cubsim::speech::SpeechModel(model.features(), model.som(), model.rnnpb(),
                                           model.labels(), model.word_pbs(), settings),
               std::invalid_argument);
}

// Version 7 keeps the front end's band scale, log compression and frequency warps, and the
// warps are chosen with the model's own SOM when it hears.
TEST(SpeechModel, KeepsTheFrontEndAndChoosesWarpsWithItsSom) {
  cubsim::speech::FeatureConfig config;
  config.band_scale = cubsim::speech::BandScale::Bark;
  config.warps = {0.94, 1.0, 1.06};
  cubsim::speech::FeatureExtractor extractor(config);
  auto model = quick_model(extractor).model;
  model.recognition().confidence_cohort = 2;
  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_warps.speech-model";
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::speech::load_speech_model(path);
  EXPECT_EQ(loaded.features().band_scale, cubsim::speech::BandScale::Bark);
  EXPECT_TRUE(loaded.features().log_compressed);
  EXPECT_EQ(loaded.features().warps, config.warps);
  EXPECT_EQ(loaded.recognition().confidence_cohort, 2);
  cubsim::speech::FeatureExtractor hearing(loaded.features());
  hearing.choose_warp_by(loaded.warp_criterion());
  const auto patterns = hearing.temporal_patterns(word("rise", 1.0));
  ASSERT_TRUE(patterns);
  // The chosen warp fits the SOM at least as well as no warp does.
  cubsim::speech::FeatureConfig plain = config;
  plain.warps = {};
  cubsim::speech::FeatureExtractor unwarped(plain);
  const auto criterion = loaded.warp_criterion();
  EXPECT_LE(criterion(*patterns),
            criterion(*unwarped.temporal_patterns(word("rise", 1.0))) + 1e-12);
  EXPECT_EQ(loaded.recognise(patterns).label, "rise");
  auto rewarped = loaded;
  EXPECT_THROW(rewarped.set_warps({1.0, 1.6}, true), std::invalid_argument);
}

// Beyond the thesis (file version 8): an ensemble member's normalised errors and template
// distances are averaged with the model's, the PBs stay the model's, and the members survive
// saving; members of another vocabulary or front end, or with members of their own, are refused.
TEST(SpeechModel, AveragesItsEnsembleMembersScoresAndKeepsThemWhenReloaded) {
  cubsim::speech::FeatureExtractor extractor({});
  const auto model = quick_model(extractor).model;
  const auto other = quick_model(extractor, 9).model;
  auto ensemble = model;
  ensemble.add_member(other);
  const auto patterns = extractor.temporal_patterns(word("fall", 1.0));
  ASSERT_TRUE(patterns);
  const auto own = model.word_scores(*patterns);
  const auto theirs = other.word_scores(*patterns);
  const auto averaged = ensemble.ensemble_word_scores(*patterns);
  ASSERT_EQ(averaged.size(), kLabels.size());
  for (size_t w = 0; w < kLabels.size(); ++w) {
    EXPECT_NEAR(averaged[w].error, (own[w].error + theirs[w].error) / 2, 1e-12);
    EXPECT_NEAR(averaged[w].template_distance,
                (own[w].template_distance + theirs[w].template_distance) / 2, 1e-12);
  }
  EXPECT_GT(std::abs(own[0].error - theirs[0].error), 1e-9);  // the restarts differ
  EXPECT_EQ(model.ensemble_word_scores(*patterns)[1].error, own[1].error);

  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_ensemble.speech-model";
  cubsim::nn::save_model(path, ensemble);
  const auto loaded = cubsim::speech::load_speech_model(path);
  ASSERT_EQ(loaded.members().size(), 1u);
  EXPECT_EQ(loaded.word_pbs()[0], model.word_pbs()[0]);
  const auto reloaded = loaded.ensemble_word_scores(*patterns);
  for (size_t w = 0; w < kLabels.size(); ++w)
    EXPECT_DOUBLE_EQ(reloaded[w].error, averaged[w].error);
  EXPECT_EQ(loaded.recognise(patterns).label, ensemble.recognise(patterns).label);

  const auto refused = [&](cubsim::speech::SpeechModel member, const std::string& named) {
    auto copy = model;
    try {
      copy.add_member(std::move(member));
      ADD_FAILURE() << "a member was taken that should be refused for: " << named;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
  };
  refused(ensemble, "members of its own");
  cubsim::speech::FeatureConfig narrow;
  narrow.analysis_window = 512;
  cubsim::speech::FeatureExtractor narrow_extractor(narrow);
  refused(quick_model(narrow_extractor).model, "front end");
  const auto trained = quick_model(extractor).model;
  cubsim::speech::SpeechModel renamed(trained.features(), trained.som(), trained.rnnpb(),
                                      {"up", "down", "level"}, trained.word_pbs(),
                                      trained.recognition());
  refused(renamed, "same words");
  // Members are added to an evaluated model chosen on validation voices, nothing else.
  cubsim::speech::EvaluationSettings evaluation;
  evaluation.ensemble_members = {path};
  cubsim::nn::Rng unused(1);
  try {
    cubsim::speech::evaluate_speech("no_corpus", cubsim::speech::vocabulary("words"), evaluation,
                                    unused);
    ADD_FAILURE() << "ensemble members without a model to evaluate were taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ensemble members"), std::string::npos) << e.what();
  }
}

// The confidence against a cohort: the best word's score over the mean of the next ones.
TEST(SpeechModel, ConfidenceIsTheBestScoreAgainstTheMeanOfTheCohort) {
  const std::vector<cubsim::speech::WordScore> scores = {{4, 0}, {1, 0}, {6, 0}, {2, 0}};
  EXPECT_NEAR(cubsim::speech::confidence_of(scores, 0, 1, 1), 0.5, 1e-9);
  EXPECT_NEAR(cubsim::speech::confidence_of(scores, 0, 1, 2), 1 - 1 / 3.0, 1e-9);
  EXPECT_NEAR(cubsim::speech::confidence_of(scores, 0, 1, 3), 0.75, 1e-9);
  EXPECT_NEAR(cubsim::speech::confidence_of(scores, 0, 1, 50), 0.75, 1e-9);  // all there are
}

TEST(SpeechModel, RefusesBadSettingsAndForeignFilesNamingWhatIsWrong) {
  cubsim::speech::FeatureConfig config;
  config.pre_emphasis = 1.5;
  try {
    cubsim::speech::FeatureExtractor extractor(config);
    ADD_FAILURE() << "a pre-emphasis of 1.5 was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pre-emphasis"), std::string::npos) << e.what();
  }
  config = {};
  config.analysis_window = 2048;
  try {
    cubsim::speech::FeatureExtractor extractor(config);
    ADD_FAILURE() << "an analysis window longer than the block was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("analysis window"), std::string::npos) << e.what();
  }
  try {
    cubsim::speech::prototype_group("en-gb+m1-s160-p50", "colour");
    ADD_FAILURE() << "prototype groups 'colour' were taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("accent"), std::string::npos) << e.what();
  }
  // A speech model file of a version newer than this build reads.
  cubsim::StateWriter future(cubsim::speech::SpeechModel::kKind,
                             cubsim::speech::SpeechModel::kVersion + 1);
  const auto path = std::filesystem::temp_directory_path() / "cubsim_speech_future.speech-model";
  cubsim::nn::write_model_file(path, future.bytes());
  try {
    cubsim::speech::load_speech_model(path);
    ADD_FAILURE() << "a future model version was loaded";
  } catch (const cubsim::nn::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
}

}  // namespace
