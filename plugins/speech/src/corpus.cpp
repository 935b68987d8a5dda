#include "speech/corpus.hpp"

#include <algorithm>
#include <stdexcept>

#include "speech/vocabulary.hpp"

namespace cubsim::speech {

std::string CorpusVoice::name() const {
  return accent + "+" + variant + "-s" + std::to_string(speed) + "-p" + std::to_string(pitch);
}

CorpusVoice parse_voice(const std::string& name) {
  const auto plus = name.find('+');
  const auto s = name.rfind("-s");
  const auto p = name.rfind("-p");
  if (plus == std::string::npos || s == std::string::npos || p == std::string::npos ||
      !(plus < s && s < p))
    throw std::invalid_argument("voice '" + name +
                                "' is not of the form ACCENT+VARIANT-sSPEED-pPITCH");
  CorpusVoice voice;
  voice.accent = name.substr(0, plus);
  accent_components(voice.accent);  // a malformed mix is refused here, naming the voice's accent
  voice.variant = name.substr(plus + 1, s - plus - 1);
  try {
    voice.speed = std::stoi(name.substr(s + 2, p - s - 2));
    voice.pitch = std::stoi(name.substr(p + 2));
  } catch (const std::logic_error&) {
    throw std::invalid_argument("voice '" + name + "' has no whole-number speed and pitch");
  }
  return voice;
}

bool is_mixed_accent(const std::string& accent) {
  return accent.find(kAccentMix) != std::string::npos;
}

std::vector<std::string> accent_components(const std::string& accent) {
  const auto mix = accent.find(kAccentMix);
  if (mix == std::string::npos) return {accent};
  std::vector<std::string> parts = {accent.substr(0, mix), accent.substr(mix + 1)};
  if (parts[0].empty() || parts[1].empty() || is_mixed_accent(parts[1]) || parts[0] == parts[1])
    throw std::invalid_argument("accent '" + accent +
                                "' is not a mix of two different accents, as "
                                "en-gb-scotland~en-gb-x-rp (sounds of the first, habits of the "
                                "second)");
  return parts;
}

std::string corpus_file_name(const std::string& label, const CorpusVoice& voice) {
  return label_to_file_stem(label) + "__" + voice.name() + ".wav";
}

std::vector<CorpusEntry> list_corpus(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder))
    throw std::runtime_error(folder.string() + ": no such corpus folder");
  std::vector<CorpusEntry> entries;
  for (const auto& item : std::filesystem::directory_iterator(folder)) {
    if (item.path().extension() != ".wav") continue;
    const std::string stem = item.path().stem().string();
    const auto split = stem.find("__");
    if (split == std::string::npos || split == 0 || split + 2 == stem.size())
      throw std::runtime_error(item.path().string() +
                               ": corpus files must be named <label>__<voice>.wav");
    entries.push_back(
        {file_stem_to_label(stem.substr(0, split)), stem.substr(split + 2), item.path()});
  }
  if (entries.empty())
    throw std::runtime_error(folder.string() + ": no <label>__<voice>.wav files in the corpus");
  std::sort(entries.begin(), entries.end(),
            [](const CorpusEntry& a, const CorpusEntry& b) { return a.path < b.path; });
  return entries;
}

}  // namespace cubsim::speech
