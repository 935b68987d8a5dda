#include <gtest/gtest.h>

#include <cmath>
#include <cubsim/nn/model_file.hpp>
#include <numbers>
#include <speech/speech_trainer.hpp>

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
      training.push_back({label, *extractor.temporal_patterns(word(label, shift))});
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

}  // namespace
