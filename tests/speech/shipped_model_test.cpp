// The commands model the project ships (models/commands.speech-model) hears the enactive
// demo's command in voices that were held out of its training.
#include <gtest/gtest.h>

#include <cubsim/nn/model_file.hpp>
#include <microphone/resampler.hpp>
#include <speech/espeak_synthesiser.hpp>
#include <speech/speech_model.hpp>
#include <speech/vocabulary.hpp>

namespace {

const std::filesystem::path kModel = std::filesystem::path(CUBSIM_SOURCE_DIR) / "models" /
                                     "commands.speech-model";

cubsim::speech::Recognition hear(const cubsim::speech::SpeechModel& model,
                                 cubsim::speech::EspeakSynthesiser& synthesiser,
                                 const std::string& text, const std::string& voice) {
  auto clip = cubsim::audio::resample(
      synthesiser.say(text, cubsim::speech::parse_voice(voice)), model.features().sample_rate);
  const std::vector<float> quiet(static_cast<size_t>(model.features().sample_rate * 0.3), 0.0f);
  clip.samples.insert(clip.samples.begin(), quiet.begin(), quiet.end());
  clip.samples.insert(clip.samples.end(), quiet.begin(), quiet.end());
  cubsim::speech::FeatureExtractor extractor(model.features());
  return model.recognise(extractor.temporal_patterns(clip.samples));
}

TEST(ShippedCommandsModel, KnowsTheTwentyEightCommands) {
  const auto model = cubsim::nn::load_model<cubsim::speech::SpeechModel>(kModel);
  EXPECT_EQ(model.labels(), cubsim::speech::vocabulary("commands").labels);
}

// West Midlands and Caribbean accents and the m7 and f4 variants were never heard in training.
TEST(ShippedCommandsModel, HearsDropBlueCubeIntoBasketInHeldOutVoices) {
  const auto model = cubsim::nn::load_model<cubsim::speech::SpeechModel>(kModel);
  cubsim::speech::EspeakSynthesiser synthesiser;
  for (const char* voice : {"en-gb+m7-s160-p50", "en-gb-x-gbcwmd+m3-s150-p45"}) {
    const auto heard = hear(model, synthesiser, "drop blue cube into basket", voice);
    EXPECT_FALSE(heard.rejected) << voice;
    EXPECT_EQ(heard.label, "drop blue cube into basket") << voice;
    EXPECT_GT(heard.confidence, 0.0) << voice;
  }
}

}  // namespace
