#include "speech/phoneme_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "speech/text_file.hpp"

namespace cubsim::speech {
namespace {

// A little slack between one span's end and the next one's begin: the times are written with
// six decimals.
constexpr double kOrderSlack = 1e-6;

[[noreturn]] void refuse(const std::filesystem::path& path, int line, const std::string& why) {
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + why +
                           "; each line is \"BEGIN END PHONEME\" in seconds, in order (write the "
                           "file again with speech_corpus)");
}

double parse_seconds(const std::string& field, const std::filesystem::path& path, int line) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(field, &used);
  } catch (const std::logic_error&) {
    refuse(path, line, "'" + field + "' is not a time in seconds");
  }
  if (used != field.size() || !std::isfinite(value) || value < 0)
    refuse(path, line, "'" + field + "' is not a time in seconds");
  return value;
}

}  // namespace

std::filesystem::path alignment_path(const std::filesystem::path& wav) {
  std::filesystem::path path = wav;
  return path.replace_extension(".phonemes");
}

PhonemeAlignment shifted(PhonemeAlignment alignment, double seconds) {
  for (PhonemeSpan& span : alignment) span.begin += seconds, span.end += seconds;
  return alignment;
}

void write_alignment(const std::filesystem::path& path, const PhonemeAlignment& alignment) {
  std::ostringstream text;
  text.precision(6);
  text << std::fixed;
  for (const PhonemeSpan& span : alignment)
    text << span.begin << ' ' << span.end << ' ' << span.name << '\n';
  write_text_atomically(path, text.str(), "phoneme alignment");
}

PhonemeAlignment read_alignment(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path.string() +
                             ": no phoneme alignment; speech_corpus writes one beside each WAV "
                             "file it synthesises");
  PhonemeAlignment alignment;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string begin, end, name, extra;
    if (!(fields >> begin >> end >> name) || (fields >> extra))
      refuse(path, number, "not three fields");
    PhonemeSpan span{parse_seconds(begin, path, number), parse_seconds(end, path, number), name};
    if (span.end < span.begin) refuse(path, number, "the phoneme ends before it begins");
    if (!alignment.empty() && span.begin + kOrderSlack < alignment.back().end)
      refuse(path, number, "the phoneme begins before the one above ends");
    alignment.push_back(std::move(span));
  }
  if (alignment.empty()) refuse(path, number, "no phoneme in the file");
  return alignment;
}

std::string phoneme_at(const PhonemeAlignment& alignment, double seconds) {
  const auto after =
      std::upper_bound(alignment.begin(), alignment.end(), seconds,
                       [](double t, const PhonemeSpan& span) { return t < span.begin; });
  if (after == alignment.begin()) return "";
  const PhonemeSpan& span = *std::prev(after);
  return seconds < span.end ? span.name : "";
}

}  // namespace cubsim::speech
