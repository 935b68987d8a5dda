// The three shipped speech models (models/<vocabulary>.speech-model) on a held-out sample made
// at test time: every word of the vocabulary and every unknown word, spoken with espeak-ng in
// voices of the held-out accents and variants, at speeds and pitches the corpus does not use.
// The floors are the accuracy and rejection measured on these samples (since the thirteenth
// round, the words' and phrases' templates of cepstra with the loudness, through a discriminant
// projection, and their fillers, accepted or rejected by a verifier fitted with each training
// accent left out, since the sixteenth round the words' also weighing which word was chosen;
// the commands' of band patterns; all from 174 training voices: words 0.975 and 0.95, phrases
// 1.0 and 1.0, commands (seed 3 alone) 0.96 and 0.97; chance 0.05, 0.08, 0.04) less about 0.1
// for other espeak-ng versions; docs/speech.md has the full held-out figures.
#include <gtest/gtest.h>

#include <cubsim/nn/model_file.hpp>
#include <microphone/resampler.hpp>
#include <speech/espeak_synthesiser.hpp>
#include <speech/speech_model.hpp>
#include <speech/vocabulary.hpp>

namespace {

using cubsim::speech::SpeechModel;

struct ShippedVocabulary {
  std::string name;
  double accuracy_floor;          // of the known words in the sample
  double unknown_rejected_floor;  // of the unknown words in the sample
};

// West Midlands and Caribbean accents and the m7 and f4 variants were never heard in training.
const std::vector<std::string> kHeldOutVoices = {"en-gb-x-gbcwmd+m2-s165-p52", "en-029+f1-s155-p42",
                                                 "en-gb+m7-s150-p58", "en-us+f4-s175-p48"};

struct SampleScores {
  double accuracy = 0, unknown_rejected = 0;
};

std::vector<float> spoken(cubsim::speech::EspeakSynthesiser& synthesiser, const std::string& text,
                          const std::string& voice, int sample_rate) {
  auto clip = cubsim::audio::resample(synthesiser.say(text, cubsim::speech::parse_voice(voice)),
                                      sample_rate);
  const std::vector<float> quiet(static_cast<size_t>(sample_rate * 0.3), 0.0f);
  clip.samples.insert(clip.samples.begin(), quiet.begin(), quiet.end());
  clip.samples.insert(clip.samples.end(), quiet.begin(), quiet.end());
  return clip.samples;
}

// espeak-ng does not start again in a process once it was terminated: one for all tests.
cubsim::speech::EspeakSynthesiser& shared_synthesiser() {
  static cubsim::speech::EspeakSynthesiser synthesiser;
  return synthesiser;
}

SampleScores score_sample(const SpeechModel& model, const cubsim::speech::Vocabulary& vocabulary) {
  cubsim::speech::EspeakSynthesiser& synthesiser = shared_synthesiser();
  cubsim::speech::FeatureExtractor extractor(model.features());
  extractor.choose_warp_by(model.warp_criterion());
  const int rate = model.features().sample_rate;
  long right = 0, known = 0, rejected = 0, unknown = 0;
  for (const std::string& voice : kHeldOutVoices) {
    for (const std::string& label : vocabulary.labels) {
      const auto r =
          model.recognise(extractor.temporal_patterns(spoken(synthesiser, label, voice, rate)));
      right += !r.rejected && r.label == label;
      ++known;
    }
    for (const std::string& label : vocabulary.out_of_vocabulary) {
      rejected +=
          model.recognise(extractor.temporal_patterns(spoken(synthesiser, label, voice, rate)))
              .rejected;
      ++unknown;
    }
  }
  return {double(right) / double(known), double(rejected) / double(unknown)};
}

void PrintTo(const ShippedVocabulary& v, std::ostream* out) {
  *out << v.name;
}

class ShippedSpeechModel : public testing::TestWithParam<ShippedVocabulary> {};

TEST_P(ShippedSpeechModel, HearsHeldOutVoicesAtItsMeasuredAccuracy) {
  const ShippedVocabulary& v = GetParam();
  const auto path =
      std::filesystem::path(CUBSIM_SOURCE_DIR) / "models" / (v.name + ".speech-model");
  const SpeechModel model = cubsim::speech::load_speech_model(path);
  const auto vocabulary = cubsim::speech::vocabulary(v.name);
  ASSERT_EQ(model.labels(), vocabulary.labels);
  const SampleScores s = score_sample(model, vocabulary);
  RecordProperty("accuracy", std::to_string(s.accuracy));
  RecordProperty("unknown_rejected", std::to_string(s.unknown_rejected));
  EXPECT_GE(s.accuracy, v.accuracy_floor) << v.name;
  EXPECT_GE(s.unknown_rejected, v.unknown_rejected_floor) << v.name;
}

// Goal selection and the enactive tests read the models with nnkit's loader, which takes the
// current file version only: the shipped files must be of it (speech_train --upgrade).
TEST(ShippedSpeechModels, AreOfTheCurrentFileVersion) {
  for (const char* name : {"words", "phrases", "commands", "enactive_commands"}) {
    const auto path =
        std::filesystem::path(CUBSIM_SOURCE_DIR) / "models" / (std::string(name) + ".speech-model");
    EXPECT_NO_THROW(cubsim::nn::load_model<SpeechModel>(path)) << path;
  }
}

INSTANTIATE_TEST_SUITE_P(Vocabularies, ShippedSpeechModel,
                         testing::Values(ShippedVocabulary{"words", 0.88, 0.82},
                                         ShippedVocabulary{"phrases", 0.90, 0.90},
                                         ShippedVocabulary{"commands", 0.87, 0.84}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
