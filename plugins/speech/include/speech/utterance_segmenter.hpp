// Cuts a continuous stream of audio blocks into utterances by their loudness. A loud block
// (RMS above `loudness`) opens an utterance, together with the quiet block before it, which
// holds the word's soft onset; `closing_quiet_blocks` quiet blocks in a row close it, so the
// short silences between the words of a command (stop closures, pauses) do not split it. An
// utterance longer than `max_samples` is closed anyway: a stream that never goes quiet (noise)
// must not grow without bound.
#ifndef CUBSIM_SPEECH_UTTERANCE_SEGMENTER_HPP
#define CUBSIM_SPEECH_UTTERANCE_SEGMENTER_HPP

#include <cstddef>
#include <optional>
#include <vector>

namespace cubsim::speech {

class UtteranceSegmenter {
 public:
  // Throws std::invalid_argument naming the setting when one is not positive.
  UtteranceSegmenter(double loudness, int closing_quiet_blocks, size_t max_samples);

  // The finished utterance when this block closes one.
  std::optional<std::vector<float>> feed(const std::vector<float>& block);

 private:
  double loudness_;
  int closing_quiet_blocks_;
  size_t max_samples_;
  std::vector<float> previous_block_, heard_;
  int quiet_run_ = 0;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_UTTERANCE_SEGMENTER_HPP
