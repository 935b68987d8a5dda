#include "speech/espeak_synthesiser.hpp"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace cubsim::speech {
namespace {

int collect_samples(short* samples, int count, espeak_EVENT* events) {
  auto* out = static_cast<std::vector<float>*>(events->user_data);
  for (int i = 0; samples != nullptr && i < count; ++i) out->push_back(samples[i] / 32768.0f);
  return 0;  // go on synthesising
}

// espeak-ng finds a voice by its file name, which is not always its language code (en-gb lives
// in gmw/en): fall back to the file of the first voice that lists the language.
std::string voice_file(const std::string& language) {
  for (const espeak_VOICE* const* voice = espeak_ListVoices(nullptr); *voice; ++voice)
    // `languages` is a sequence of (priority byte, NUL-terminated name), ended by a zero byte.
    for (const char* entry = (*voice)->languages; entry && *entry;
         entry += std::strlen(entry + 1) + 2)
      if (language == entry + 1) return (*voice)->identifier;
  return language;
}

// The variants espeak-ng ships, by the file names it finds them by ("adam" for !v/adam). It
// says an unknown variant in the plain voice without an error, so they are checked here.
std::vector<std::string> variant_names() {
  espeak_VOICE variants{};
  variants.languages = "variant";
  std::vector<std::string> names;
  for (const espeak_VOICE* const* voice = espeak_ListVoices(&variants); voice && *voice; ++voice) {
    const std::string identifier = (*voice)->identifier;
    names.push_back(identifier.substr(identifier.rfind('/') + 1));
  }
  return names;
}

}  // namespace

EspeakSynthesiser::EspeakSynthesiser() {
  sample_rate_ = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, 0);
  if (sample_rate_ <= 0)
    throw std::runtime_error("espeak-ng cannot start: is the espeak-ng-data package installed?");
  espeak_SetSynthCallback(&collect_samples);
  variants_ = variant_names();
}

EspeakSynthesiser::~EspeakSynthesiser() {
  espeak_Terminate();
}

audio::Clip EspeakSynthesiser::say(const std::string& text, const CorpusVoice& voice) {
  if (std::find(variants_.begin(), variants_.end(), voice.variant) == variants_.end())
    throw std::runtime_error("espeak-ng has no variant '" + voice.variant + "' (voice " +
                             voice.name() + "; see espeak-ng --voices=variant, file names)");
  const std::string name = voice_file(voice.accent) + "+" + voice.variant;
  if (espeak_SetVoiceByName(voice.espeak_name().c_str()) != EE_OK &&
      espeak_SetVoiceByName(name.c_str()) != EE_OK)
    throw std::runtime_error("espeak-ng has no voice '" + voice.espeak_name() +
                             "' (see espeak-ng --voices)");
  espeak_SetParameter(espeakRATE, voice.speed, 0);
  espeak_SetParameter(espeakPITCH, voice.pitch, 0);
  std::vector<float> samples;
  const espeak_ERROR status = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                           espeakCHARS_UTF8, nullptr, &samples);
  if (status != EE_OK || samples.empty())
    throw std::runtime_error("espeak-ng could not say '" + text + "' in voice " + voice.name());
  return {sample_rate_, std::move(samples)};
}

}  // namespace cubsim::speech
