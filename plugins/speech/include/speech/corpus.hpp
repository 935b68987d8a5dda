// A speech corpus is a folder of `<label>__<voice>.wav` files (spaces in the label written as
// underscores). A voice is `<accent>+<variant>-s<speed>-p<pitch>`, e.g. en-gb+f2-s150-p60:
// the espeak-ng voice, its variant, words per minute and pitch (0-99).
#ifndef CUBSIM_SPEECH_CORPUS_HPP
#define CUBSIM_SPEECH_CORPUS_HPP

#include <filesystem>
#include <string>
#include <vector>

namespace cubsim::speech {

struct CorpusVoice {
  std::string accent;   // espeak-ng voice, e.g. en-gb-scotland
  std::string variant;  // m1..m8, f1..f5 or a named espeak-ng variant (adam, klatt, ...)
  int speed = 160;
  int pitch = 50;

  std::string name() const;
  std::string espeak_name() const { return accent + "+" + variant; }
  bool operator==(const CorpusVoice&) const = default;
};

// Parses a voice name; throws std::invalid_argument quoting it when it is malformed.
CorpusVoice parse_voice(const std::string& name);

// A mixed accent `P~R` (beyond the thesis) speaks with the sounds of accent P, its phoneme
// table, and the habits of accent R: R's spelling rules, sound replacements and rhythm. Mixing
// the training accents gives accents the templates have not heard without borrowing anything
// from an accent held out. Mixed voices are training material only.
inline constexpr char kAccentMix = '~';
bool is_mixed_accent(const std::string& accent);
// The accents a voice's accent is made of: {P, R} for P~R, else the accent itself. Throws
// std::invalid_argument quoting a mixed accent that is not two different plain accents.
std::vector<std::string> accent_components(const std::string& accent);

struct CorpusEntry {
  std::string label;
  std::string voice;
  std::filesystem::path path;
};

std::string corpus_file_name(const std::string& label, const CorpusVoice& voice);

// Every `<label>__<voice>.wav` in `folder`, sorted by file name. Throws naming the folder when
// it does not exist or holds no such file, and naming any .wav file not of that form.
std::vector<CorpusEntry> list_corpus(const std::filesystem::path& folder);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_CORPUS_HPP
