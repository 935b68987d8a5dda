#include "microphone/utterance_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "microphone/resampler.hpp"

namespace cubsim::audio {

UtteranceCue parse_utterance_cue(const std::string& text, const std::filesystem::path& folder) {
  const auto colon = text.find(':');
  const auto fail = [&] {
    return std::invalid_argument("utterance '" + text +
                                 "' is not of the form TIME:FILE, e.g. 2.0:apple__en-gb.wav");
  };
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) throw fail();
  UtteranceCue cue;
  try {
    size_t used = 0;
    cue.start_time = std::stod(text.substr(0, colon), &used);
    if (used != colon) throw fail();
  } catch (const std::logic_error&) {
    throw fail();
  }
  if (!(cue.start_time >= 0)) throw fail();
  cue.file = text.substr(colon + 1);
  if (cue.file.is_relative()) cue.file = folder / cue.file;
  return cue;
}

void UtteranceSchedule::add(const UtteranceCue& cue) {
  utterances_.push_back({cue, read_clip_at(cue.file, sample_rate_), cue.file.string()});
}

void UtteranceSchedule::add(double start_time, const Clip& clip, std::string source) {
  if (!(start_time >= 0)) throw std::invalid_argument(source + ": start time must be >= 0");
  utterances_.push_back({{start_time, {}}, resample(clip, sample_rate_), std::move(source)});
}

std::vector<float> UtteranceSchedule::block(int64_t first, int count) const {
  std::vector<float> out(static_cast<size_t>(count), 0.0f);
  for (const auto& utterance : utterances_) {
    const auto start = static_cast<int64_t>(std::llround(utterance.cue.start_time * sample_rate_));
    const auto length = static_cast<int64_t>(utterance.clip.samples.size());
    const int64_t from = std::max(first, start);
    const int64_t to = std::min(first + count, start + length);
    for (int64_t i = from; i < to; ++i)
      out[static_cast<size_t>(i - first)] += utterance.clip.samples[static_cast<size_t>(i - start)];
  }
  for (float& sample : out) sample = std::clamp(sample, -1.0f, 1.0f);
  return out;
}

}  // namespace cubsim::audio
