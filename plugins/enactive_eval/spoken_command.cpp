#include "spoken_command.hpp"

#include <algorithm>
#include <microphone/resampler.hpp>

#include "speech/espeak_synthesiser.hpp"
#include "speech/spoken_cue.hpp"

namespace enactive_eval {

Voice::Voice(int sample_rate, int block_size)
    : rate_(sample_rate),
      block_(block_size),
      synthesiser_(std::make_unique<cubsim::speech::EspeakSynthesiser>()) {}

Voice::~Voice() = default;

void Voice::say(const std::string& text, const std::string& voice, int64_t start) {
  const cubsim::audio::Clip clip = cubsim::audio::resample(
      synthesiser_->say(text, cubsim::speech::parse_spoken_voice(voice)), rate_);
  const int64_t from = std::max(start, end_);
  const auto offset = static_cast<size_t>(from - next_);
  if (pending_.size() < offset + clip.samples.size())
    pending_.resize(offset + clip.samples.size(), 0);
  std::copy(clip.samples.begin(), clip.samples.end(), pending_.begin() + static_cast<long>(offset));
  end_ = from + static_cast<int64_t>(clip.samples.size());
}

cubsim::Audio Voice::next_block() {
  cubsim::Audio block;
  block.sample_rate = static_cast<uint32_t>(rate_);
  block.samples.assign(static_cast<size_t>(block_), 0.0f);
  const size_t n = std::min(pending_.size(), static_cast<size_t>(block_));
  std::copy_n(pending_.begin(), n, block.samples.begin());
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(n));
  next_ += block_;
  return block;
}

}  // namespace enactive_eval
