// The experimenter's voice: a command synthesised with espeak-ng in a given voice, resampled to
// the microphone's rate and handed out in fixed-size blocks on the audio port, as the
// microphone plugin does with its recordings.
#pragma once

#include <cubsim/messages.hpp>
#include <memory>
#include <string>
#include <vector>

namespace cubsim::speech {
class EspeakSynthesiser;
}

namespace enactive_eval {

class Voice {
 public:
  Voice(int sample_rate, int block_size);
  ~Voice();

  // Starts saying `text` at sample `start` (after what is still being said). Throws naming the
  // voice when espeak-ng does not know it.
  void say(const std::string& text, const std::string& voice, int64_t start);
  // The next block (silence when nothing is said), advancing the stream by one block.
  cubsim::Audio next_block();
  int64_t next_sample() const { return next_; }
  int sample_rate() const { return rate_; }
  int block_size() const { return block_; }
  // The sample at which everything said so far has been heard.
  int64_t end_of_speech() const { return end_; }

 private:
  int rate_, block_;
  std::unique_ptr<cubsim::speech::EspeakSynthesiser> synthesiser_;
  std::vector<float> pending_;  // samples from next_ on
  int64_t next_ = 0, end_ = 0;
};

}  // namespace enactive_eval
