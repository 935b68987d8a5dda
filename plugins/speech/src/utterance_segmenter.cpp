#include "speech/utterance_segmenter.hpp"

#include <cmath>
#include <stdexcept>

namespace cubsim::speech {
namespace {

double rms(const std::vector<float>& samples) {
  double power = 0;
  for (float s : samples) power += double(s) * s;
  return samples.empty() ? 0.0 : std::sqrt(power / static_cast<double>(samples.size()));
}

}  // namespace

UtteranceSegmenter::UtteranceSegmenter(double loudness, int closing_quiet_blocks,
                                       size_t max_samples)
    : loudness_(loudness), closing_quiet_blocks_(closing_quiet_blocks), max_samples_(max_samples) {
  if (!(loudness > 0)) throw std::invalid_argument("the loudness threshold must be positive");
  if (closing_quiet_blocks < 1)
    throw std::invalid_argument("at least one quiet block must close an utterance");
  if (max_samples < 1) throw std::invalid_argument("the longest utterance must be positive");
}

std::optional<std::vector<float>> UtteranceSegmenter::feed(const std::vector<float>& block) {
  const bool loud = rms(block) > loudness_;
  if (heard_.empty()) {
    if (loud) {
      heard_ = previous_block_;
      heard_.insert(heard_.end(), block.begin(), block.end());
      quiet_run_ = 0;
    } else {
      previous_block_ = block;
    }
    return std::nullopt;
  }
  heard_.insert(heard_.end(), block.begin(), block.end());
  quiet_run_ = loud ? 0 : quiet_run_ + 1;
  if (quiet_run_ < closing_quiet_blocks_ && heard_.size() < max_samples_) return std::nullopt;
  std::vector<float> utterance = std::move(heard_);
  heard_.clear();
  previous_block_ = block;
  quiet_run_ = 0;
  return utterance;
}

}  // namespace cubsim::speech
