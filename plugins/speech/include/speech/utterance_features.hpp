// From the samples of one utterance to its temporal patterns: the speech part is found by its
// energy, then 20 FFT blocks of 1,024 samples, evenly spaced over it (overlapping for short
// words), each become one spectral feature vector. A word thus always gives 20 patterns,
// whatever its length, as in the thesis.
#ifndef CUBSIM_SPEECH_UTTERANCE_FEATURES_HPP
#define CUBSIM_SPEECH_UTTERANCE_FEATURES_HPP

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "speech/spectral_bands.hpp"
#include "speech/spectrum.hpp"

namespace cubsim::speech {

struct FeatureConfig {
  int sample_rate = 8000;
  int block_size = 1024;
  int patterns = 20;
  int bands = 24;
  // Subtract the utterance's mean band spectrum from every pattern: what stays the same over a
  // whole utterance is the speaker's vocal tract and the channel, not the word.
  bool utterance_normalised = true;
  // y[n] = x[n] - pre_emphasis * x[n-1] before the FFT: lifts the weak upper formants against
  // the voiced low end, which varies most between speakers. 0 = none (the thesis's spectrum).
  double pre_emphasis = 0.0;
  // Samples of the 1,024-sample block that the FFT sees around the pattern's centre (Hann
  // window); the block size = the whole block, as in the thesis. A short word of 0.4 s spans
  // only 3 blocks, so its 20 patterns of whole blocks overlap and barely differ; shorter
  // windows let them follow the word's sounds.
  int analysis_window = 1024;
};

struct SpeechSpan {
  size_t begin = 0, end = 0;  // samples [begin, end)
};

// The span from the first to the last loud frame, or nothing when no part of the clip stands
// out from its own background (silence, steady noise) or the loud part is under 80 ms.
std::optional<SpeechSpan> find_speech(const std::vector<float>& samples, int sample_rate);

class FeatureExtractor {
 public:
  explicit FeatureExtractor(const FeatureConfig& config);

  // One row per temporal pattern, one column per band; nothing when there is no speech.
  std::optional<Eigen::MatrixXd> temporal_patterns(const std::vector<float>& samples);

  const FeatureConfig& config() const { return config_; }

 private:
  FeatureConfig config_;
  SpectrumAnalyser analyser_;
  SpectralBands bands_;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_UTTERANCE_FEATURES_HPP
