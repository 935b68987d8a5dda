#include "speech/spoken_cue.hpp"

#include <stdexcept>

namespace cubsim::speech {
namespace {

constexpr const char* kForm = "TIME|VOICE|TEXT, e.g. 2.0|en-gb+m3|drop blue cube into basket";

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\n\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\n\r") - first + 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t begin = 0;
  for (size_t at; (at = text.find(separator, begin)) != std::string::npos; begin = at + 1)
    parts.push_back(text.substr(begin, at - begin));
  parts.push_back(text.substr(begin));
  return parts;
}

double parse_time(const std::string& text, const std::string& cue) {
  size_t used = 0;
  double time = -1;
  try {
    time = std::stod(text, &used);
  } catch (const std::logic_error&) {
    used = 0;
  }
  if (used != text.size() || !(time >= 0) || time > 1e6)
    throw std::invalid_argument("spoken cue '" + cue + "': time '" + text +
                                "' is not a number of seconds >= 0 (form " + kForm + ")");
  return time;
}

SpokenCue parse_cue(const std::string& cue) {
  const std::vector<std::string> fields = split(cue, '|');
  if (fields.size() != 3)
    throw std::invalid_argument("spoken cue '" + cue + "' is not of the form " + kForm);
  SpokenCue spoken;
  spoken.start_time = parse_time(trimmed(fields[0]), cue);
  try {
    spoken.voice = parse_spoken_voice(trimmed(fields[1]));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("spoken cue '" + cue + "': " + e.what());
  }
  spoken.text = trimmed(fields[2]);
  if (spoken.text.empty())
    throw std::invalid_argument("spoken cue '" + cue + "' has no text to say (form " + kForm + ")");
  return spoken;
}

}  // namespace

CorpusVoice parse_spoken_voice(const std::string& name) {
  const auto plus = name.find('+');
  if (plus == std::string::npos || plus == 0 || plus + 1 == name.size())
    throw std::invalid_argument("voice '" + name +
                                "' is not of the form ACCENT+VARIANT (e.g. en-gb+m3) or "
                                "ACCENT+VARIANT-sSPEED-pPITCH");
  if (name.find("-s", plus) != std::string::npos) {
    CorpusVoice voice = parse_voice(name);
    if (voice.speed < 80 || voice.speed > 450 || voice.pitch < 0 || voice.pitch > 99)
      throw std::invalid_argument("voice '" + name +
                                  "': speed must be 80-450 words per minute, pitch 0-99");
    return voice;
  }
  return {name.substr(0, plus), name.substr(plus + 1), 160, 50};
}

std::vector<SpokenCue> parse_spoken_cues(const std::string& say) {
  std::vector<SpokenCue> cues;
  if (trimmed(say).empty()) return cues;
  for (const std::string& cue : split(say, ';')) {
    if (trimmed(cue).empty())
      throw std::invalid_argument("empty spoken cue in '" + say + "' (cues are " + kForm +
                                  ", separated by ';')");
    cues.push_back(parse_cue(trimmed(cue)));
  }
  return cues;
}

}  // namespace cubsim::speech
