// The SOM's view of a spectrum: magnitudes summed into mel-spaced bands, on a log scale, then
// standardised (zero mean, unit variance over the bands).
//
// Why not the raw 513 magnitudes: their fine structure is the speaker's pitch harmonics, which
// differ between every voice, while the broad envelope (formants) is what a word shares across
// voices. Log and standardising make the feature independent of loudness.
#ifndef CUBSIM_SPEECH_SPECTRAL_BANDS_HPP
#define CUBSIM_SPEECH_SPECTRAL_BANDS_HPP

#include <Eigen/Dense>

namespace cubsim::speech {

class SpectralBands {
 public:
  // Triangular mel filters between low_hz and high_hz over an FFT of `block_size` samples.
  SpectralBands(int bands, int block_size, int sample_rate, double low_hz = 100,
                double high_hz = 3800);

  Eigen::VectorXd features(const Eigen::VectorXd& magnitudes) const;
  int bands() const { return static_cast<int>(filters_.rows()); }

 private:
  Eigen::MatrixXd filters_;  // bands x bins
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_SPECTRAL_BANDS_HPP
