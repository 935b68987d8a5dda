// Utterances placed on the microphone's time line ("at t = 2 s, play file X") and mixed into
// consecutive fixed-size blocks, as a real microphone would deliver them: silence where
// nothing is scheduled, overlapping utterances summed.
#ifndef CUBSIM_MICROPHONE_UTTERANCE_SCHEDULE_HPP
#define CUBSIM_MICROPHONE_UTTERANCE_SCHEDULE_HPP

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "microphone/wav_file.hpp"

namespace cubsim::audio {

struct UtteranceCue {
  double start_time = 0;  // seconds of simulation time
  std::filesystem::path file;
};

// Parses "TIME:FILE" (e.g. "2.0:words/apple__en-gb.wav"); a relative FILE is taken from
// `folder`. Throws std::invalid_argument quoting the text when it is not of that form.
UtteranceCue parse_utterance_cue(const std::string& text, const std::filesystem::path& folder);

struct ScheduledUtterance {
  UtteranceCue cue;    // for a clip made at run time, `file` is empty
  Clip clip;           // at the schedule's sample rate
  std::string source;  // the file, or what made the clip (e.g. the text spoken)
};

class UtteranceSchedule {
 public:
  explicit UtteranceSchedule(int sample_rate) : sample_rate_(sample_rate) {}

  // Reads the cue's file (resampled to the schedule's rate) and places it on the time line.
  void add(const UtteranceCue& cue);
  // Places a clip made at run time (resampled to the schedule's rate) on the time line.
  void add(double start_time, const Clip& clip, std::string source);
  // Samples [first, first + count) of the mixed time line, clipped to [-1, 1].
  std::vector<float> block(int64_t first, int count) const;

  int sample_rate() const { return sample_rate_; }
  const std::vector<ScheduledUtterance>& utterances() const { return utterances_; }

 private:
  int sample_rate_;
  std::vector<ScheduledUtterance> utterances_;
};

}  // namespace cubsim::audio

#endif  // CUBSIM_MICROPHONE_UTTERANCE_SCHEDULE_HPP
