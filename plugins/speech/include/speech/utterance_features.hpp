// From the samples of one utterance to its temporal patterns: the speech part is found by its
// energy, then 20 FFT blocks of 1,024 samples, evenly spaced over it (overlapping for short
// words), each become one spectral feature vector. A word thus always gives 20 patterns,
// whatever its length, as in the thesis.
#ifndef CUBSIM_SPEECH_UTTERANCE_FEATURES_HPP
#define CUBSIM_SPEECH_UTTERANCE_FEATURES_HPP

#include <Eigen/Dense>
#include <functional>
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
  // Beyond the thesis (model file version 7): the bands' spacing, and whether their power is
  // log-compressed before standardising.
  BandScale band_scale = BandScale::Mel;
  bool log_compressed = true;
  // Vocal-tract-length normalisation: the frequency warps tried on each utterance (empty or
  // {1}: none); the one whose patterns the trained SOM fits best is kept
  // (FeatureExtractor::choose_warp_by), as a speaker-independent model picks the warp of a
  // new speaker.
  std::vector<double> warps;
  // How a new utterance's warp is chosen: false by the SOM's fit (SpeechModel::
  // som_fit_criterion), true by the nearest training trajectory of any word, that is jointly
  // with the word (SpeechModel::warp_criterion), when the model has templates.
  bool warp_by_templates = false;
  // Beyond the thesis (model file version 10): cepstra for the templates alone. With N > 0,
  // each pattern's row gains N columns after its `bands`: the first N cepstral coefficients
  // (DCT of the band log energies; c0 is the loudness, which the standardised bands drop),
  // minus their mean over the utterance, c0 times `template_energy_weight`. The SOM hears the
  // first `bands` columns alone (som_part); the templates compare the cepstra
  // (TemplateFeatures::Cepstra). Why: the loudness contour marks the stops and vowels of a
  // short word, and low cepstra keep the envelope without the detail voices differ in.
  int template_cepstra = 0;
  double template_energy_weight = 1.0;
  // Beyond the thesis (model file version 14): with a weight above 0, the cepstra are followed
  // by as many delta cepstra, each pattern's regression slope over its two neighbours on either
  // side (the ends repeated), times this weight. Why: how the envelope moves from sound to
  // sound is shared by voices and accents more than where it lies (Furui 1986).
  double template_delta_weight = 0.0;
  // The template features' columns: the cepstra and their deltas.
  int template_columns() const { return template_cepstra * (template_delta_weight > 0 ? 2 : 1); }
  int columns() const { return bands + template_columns(); }
};

// The columns of a pattern matrix the SOM hears: the standardised bands.
inline auto som_part(const Eigen::MatrixXd& patterns, int bands) {
  return patterns.leftCols(bands);
}
// The template cepstra that follow them (none without template_cepstra).
inline auto cepstra_part(const Eigen::MatrixXd& patterns, int bands) {
  return patterns.rightCols(patterns.cols() - bands);
}

// Each row's regression slope over its two neighbours on either side (the first and last rows
// repeated beyond the ends): the delta coefficients of speech recognition.
Eigen::MatrixXd delta_coefficients(const Eigen::MatrixXd& rows);

struct SpeechSpan {
  size_t begin = 0, end = 0;  // samples [begin, end)
};

// The span from the first to the last loud frame, or nothing when no part of the clip stands
// out from its own background (silence, steady noise) or the loud part is under 80 ms.
std::optional<SpeechSpan> find_speech(const std::vector<float>& samples, int sample_rate);

// The sample at the centre of temporal pattern `pattern` of `patterns`, evenly spread over the
// span.
double pattern_centre(const SpeechSpan& span, int pattern, int patterns);

class FeatureExtractor {
 public:
  explicit FeatureExtractor(const FeatureConfig& config);

  // One row per temporal pattern, one column per band (and per template cepstrum); nothing when
  // there is no speech.
  // With several warps and a criterion: the patterns of the warp with the smallest criterion;
  // without a criterion: those of the warp nearest 1.
  std::optional<Eigen::MatrixXd> temporal_patterns(const std::vector<float>& samples);

  // The times (seconds from the clip's start) of the centres of the temporal patterns, one per
  // row of temporal_patterns; empty without speech.
  std::vector<double> pattern_times(const std::vector<float>& samples) const;

  // The patterns under every warp (every_warp) or the neutral one alone; empty without speech.
  std::vector<Eigen::MatrixXd> patterns_per_warp(const std::vector<float>& samples,
                                                 bool every_warp = true);

  // How badly normalised patterns fit what training heard (smaller is better), e.g. the SOM's
  // mean quantisation error; an empty function drops the choice.
  using WarpCriterion = std::function<double(const Eigen::MatrixXd&)>;
  void choose_warp_by(WarpCriterion criterion) { criterion_ = std::move(criterion); }
  // The warp the last utterance was heard with (1 without warps).
  double last_warp() const { return last_warp_; }

  const FeatureConfig& config() const { return config_; }

 private:
  FeatureConfig config_;
  SpectrumAnalyser analyser_;
  std::vector<double> warps_;
  std::vector<SpectralBands> bands_;  // one per warp
  size_t neutral_ = 0;                // the warp nearest 1
  Eigen::MatrixXd cepstral_basis_;    // template_cepstra x bands: the orthonormal DCT-II rows
  WarpCriterion criterion_;
  double last_warp_ = 1.0;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_UTTERANCE_FEATURES_HPP
