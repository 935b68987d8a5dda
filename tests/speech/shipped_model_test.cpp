// The commands model the project ships (models/commands.speech-model) hears the enactive
// demo's command in voices that were held out of its training.
#include <gtest/gtest.h>

#include <cubsim/nn/model_file.hpp>
#include <microphone/resampler.hpp>
#include <speech/espeak_synthesiser.hpp>
#include <speech/speech_model.hpp>
#include <speech/vocabulary.hpp>

namespace {

const std::filesystem::path kModel =
    std::filesystem::path(CUBSIM_SOURCE_DIR) / "models" / "commands.speech-model";

cubsim::speech::Recognition hear(const cubsim::speech::SpeechModel& model,
                                 cubsim::speech::EspeakSynthesiser& synthesiser,
                                 const std::string& text, const std::string& voice) {
  auto clip = cubsim::audio::resample(synthesiser.say(text, cubsim::speech::parse_voice(voice)),
                                      model.features().sample_rate);
  const std::vector<float> quiet(static_cast<size_t>(model.features().sample_rate * 0.3), 0.0f);
  clip.samples.insert(clip.samples.begin(), quiet.begin(), quiet.end());
  clip.samples.insert(clip.samples.end(), quiet.begin(), quiet.end());
  cubsim::speech::FeatureExtractor extractor(model.features());
  extractor.choose_warp_by(model.warp_criterion());
  return model.recognise(extractor.temporal_patterns(clip.samples));
}

TEST(ShippedCommandsModel, KnowsTheTwentyEightCommands) {
  const auto model = cubsim::speech::load_speech_model(kModel);
  EXPECT_EQ(model.labels(), cubsim::speech::vocabulary("commands").labels);
}

// The West Midlands accent (en-gb-x-gbcwmd) was never heard in training, nor en-gb+m3 at this
// speed and pitch (the corpus has it at 180 words per minute, pitch 70). Not every held-out
// voice works: the m7 variant is mostly heard as "drop green cube into basket"
// (docs/speech.md gives the accuracy over all held-out voices).
TEST(ShippedCommandsModel, HearsDropBlueCubeIntoBasketInHeldOutVoices) {
  const auto model = cubsim::speech::load_speech_model(kModel);
  cubsim::speech::EspeakSynthesiser synthesiser;
  for (const char* voice :
       {"en-gb-x-gbcwmd+m3-s150-p45", "en-gb-x-gbcwmd+m1-s160-p50", "en-gb+m3-s160-p50"}) {
    const auto heard = hear(model, synthesiser, "drop blue cube into basket", voice);
    EXPECT_FALSE(heard.rejected) << voice;
    EXPECT_EQ(heard.label, "drop blue cube into basket") << voice;
    EXPECT_GT(heard.confidence, 0.0) << voice;
  }
}

}  // namespace
