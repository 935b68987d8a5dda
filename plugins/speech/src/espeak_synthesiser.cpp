#include "speech/espeak_synthesiser.hpp"

#include <espeak-ng/speak_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cubsim::speech {
namespace {

// What one espeak_Synth call produces: the samples, and where each phoneme begins (in samples).
struct Spoken {
  std::vector<float> samples;
  std::vector<std::pair<int, std::string>> phoneme_starts;
};

int collect_samples(short* samples, int count, espeak_EVENT* events) {
  auto* out = static_cast<Spoken*>(events->user_data);
  for (int i = 0; samples != nullptr && i < count; ++i)
    out->samples.push_back(samples[i] / 32768.0f);
  for (const espeak_EVENT* e = events; e->type != espeakEVENT_LIST_TERMINATED; ++e)
    if (e->type == espeakEVENT_PHONEME)
      out->phoneme_starts.emplace_back(
          e->sample, std::string(e->id.string, strnlen(e->id.string, sizeof e->id.string)));
  return 0;  // go on synthesising
}

// Each phoneme lasts until the next begins, the last until the end of the samples.
PhonemeAlignment alignment_of(const Spoken& spoken, int sample_rate) {
  PhonemeAlignment alignment;
  const auto total = static_cast<int>(spoken.samples.size());
  for (size_t i = 0; i < spoken.phoneme_starts.size(); ++i) {
    const int begin = std::min(spoken.phoneme_starts[i].first, total);
    const int end = i + 1 < spoken.phoneme_starts.size()
                        ? std::min(spoken.phoneme_starts[i + 1].first, total)
                        : total;
    alignment.push_back({static_cast<double>(begin) / sample_rate,
                         static_cast<double>(std::max(begin, end)) / sample_rate,
                         spoken.phoneme_starts[i].second});
  }
  return alignment;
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

// espeak-ng copies voice names and files into buffers of this many characters.
constexpr size_t kEspeakNameLength = 40;

// The text of the voice file espeak-ng says `accent` with, from its data folder.
std::string voice_file_text(const std::string& accent) {
  const char* data = nullptr;
  espeak_Info(&data);
  const std::string identifier = voice_file(accent);
  for (const char* folder : {"/lang/", "/voices/"}) {
    std::ifstream in(std::string(data ? data : "") + folder + identifier);
    if (!in) continue;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  throw std::runtime_error("espeak-ng has no voice file for the accent '" + accent +
                           "' (see espeak-ng --voices=en)");
}

bool starts_with_word(const std::string& line, const std::string& word) {
  return line.rfind(word, 0) == 0 && (line.size() == word.size() ||
                                      std::isspace(static_cast<unsigned char>(line[word.size()])));
}

// A voice file saying P~R: R's file (its spelling rules, replacements, rhythm and tunes) with
// the phoneme table of P's, that is P's sounds. A file without a table uses espeak-ng's "en".
std::string mixed_voice_text(const std::string& accent) {
  const std::vector<std::string> parts = accent_components(accent);
  std::string table = "en";
  std::istringstream sounds(voice_file_text(parts[0]));
  for (std::string line; std::getline(sounds, line);)
    if (starts_with_word(line, "phonemes"))
      table = line.substr(line.find_first_not_of(" \t", std::strlen("phonemes")));
  std::ostringstream out;
  out << "name " << accent.substr(0, kEspeakNameLength - 1) << "\n";
  std::istringstream habits(voice_file_text(parts[1]));
  for (std::string line; std::getline(habits, line);)
    if (!starts_with_word(line, "name") && !starts_with_word(line, "phonemes")) out << line << "\n";
  // Last: each `language` line sets the table anew.
  out << "phonemes " << table << "\n";
  return out.str();
}

}  // namespace

EspeakSynthesiser::EspeakSynthesiser() {
  sample_rate_ =
      espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_PHONEME_EVENTS);
  if (sample_rate_ <= 0)
    throw std::runtime_error("espeak-ng cannot start: is the espeak-ng-data package installed?");
  espeak_SetSynthCallback(&collect_samples);
  variants_ = variant_names();
}

EspeakSynthesiser::~EspeakSynthesiser() {
  espeak_Terminate();
  std::error_code ignored;
  if (!mixed_folder_.empty()) std::filesystem::remove_all(mixed_folder_, ignored);
}

// espeak-ng loads a voice file by its path, which it lowercases and which with the variant must
// fit its 40-character buffers: short lowercase names in a folder of /tmp, written once per
// synthesiser.
std::string EspeakSynthesiser::mixed_voice_file(const std::string& accent) {
  for (int attempt = 0; mixed_folder_.empty() && attempt < 100; ++attempt) {
    const std::filesystem::path folder =
        "/tmp/cubsim-mix-" + std::to_string(getpid()) + "-" + std::to_string(attempt);
    std::error_code failed;
    if (std::filesystem::create_directory(folder, failed)) mixed_folder_ = folder;
  }
  if (mixed_folder_.empty())
    throw std::runtime_error("cannot make a folder in /tmp for mixed accents' voice files");
  auto known = std::find(mixed_accents_.begin(), mixed_accents_.end(), accent);
  const auto file = mixed_folder_ / std::to_string(known - mixed_accents_.begin());
  if (known == mixed_accents_.end()) {
    std::ofstream(file) << mixed_voice_text(accent);
    if (!std::filesystem::exists(file))
      throw std::runtime_error("cannot write the voice file " + file.string());
    mixed_accents_.push_back(accent);
  }
  return file.string();
}

audio::Clip EspeakSynthesiser::say(const std::string& text, const CorpusVoice& voice) {
  return say_aligned(text, voice).clip;
}

AlignedClip EspeakSynthesiser::say_aligned(const std::string& text, const CorpusVoice& voice) {
  if (std::find(variants_.begin(), variants_.end(), voice.variant) == variants_.end())
    throw std::runtime_error("espeak-ng has no variant '" + voice.variant + "' (voice " +
                             voice.name() + "; see espeak-ng --voices=variant, file names)");
  if (is_mixed_accent(voice.accent)) {
    const std::string file = mixed_voice_file(voice.accent) + "+" + voice.variant;
    if (file.size() >= kEspeakNameLength || espeak_SetVoiceByFile(file.c_str()) != EE_OK)
      throw std::runtime_error("espeak-ng cannot say the mixed voice " + voice.name() + " from " +
                               file);
  } else {
    const std::string name = voice_file(voice.accent) + "+" + voice.variant;
    if (espeak_SetVoiceByName(voice.espeak_name().c_str()) != EE_OK &&
        espeak_SetVoiceByName(name.c_str()) != EE_OK)
      throw std::runtime_error("espeak-ng has no voice '" + voice.espeak_name() +
                               "' (see espeak-ng --voices)");
  }
  espeak_SetParameter(espeakRATE, voice.speed, 0);
  espeak_SetParameter(espeakPITCH, voice.pitch, 0);
  Spoken spoken;
  const espeak_ERROR status = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                           espeakCHARS_UTF8 | espeakPHONEMES, nullptr, &spoken);
  if (status != EE_OK || spoken.samples.empty())
    throw std::runtime_error("espeak-ng could not say '" + text + "' in voice " + voice.name());
  PhonemeAlignment alignment = alignment_of(spoken, sample_rate_);
  return {{sample_rate_, std::move(spoken.samples)}, std::move(alignment)};
}

}  // namespace cubsim::speech
