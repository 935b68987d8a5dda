// The SOM's view of a spectrum: magnitudes summed into mel- (or bark-) spaced bands, on a log
// scale, then standardised (zero mean, unit variance over the bands).
//
// Why not the raw 513 magnitudes: their fine structure is the speaker's pitch harmonics, which
// differ between every voice, while the broad envelope (formants) is what a word shares across
// voices. Log and standardising make the feature independent of loudness.
//
// A frequency warp (vocal-tract-length normalisation) moves the filters: a band centred at f
// on the normalised axis collects the energy the speaker has at about f / warp, so a shorter
// vocal tract (formants higher, warp < 1) is heard on the same bands as a longer one.
#ifndef CUBSIM_SPEECH_SPECTRAL_BANDS_HPP
#define CUBSIM_SPEECH_SPECTRAL_BANDS_HPP

#include <Eigen/Dense>
#include <string>

namespace cubsim::speech {

enum class BandScale { Mel = 0, Bark = 1 };

// "mel" or "bark"; throws naming the value otherwise.
BandScale band_scale_from_name(const std::string& name);

struct BandLayout {
  BandScale scale = BandScale::Mel;
  // Physical frequency = normalised frequency / warp up to 80 % of high_hz, then a straight
  // line to high_hz (piecewise-linear VTLN, so the top band stays inside the spectrum);
  // 1 = no warp. Must be in (0.8, 1.25).
  double warp = 1.0;
  // false: the bands' power standardised as it is (to measure what the log brings).
  bool log_compressed = true;
};

class SpectralBands {
 public:
  // Triangular filters between low_hz and high_hz over an FFT of `block_size` samples.
  SpectralBands(int bands, int block_size, int sample_rate, double low_hz = 100,
                double high_hz = 3800, BandLayout layout = {});

  Eigen::VectorXd features(const Eigen::VectorXd& magnitudes) const;
  // The bands' log power itself, before standardising: what cepstra are taken of, and what
  // keeps the loudness a standardised pattern drops.
  Eigen::VectorXd log_energies(const Eigen::VectorXd& magnitudes) const;
  int bands() const { return static_cast<int>(filters_.rows()); }

 private:
  Eigen::VectorXd band_energies(const Eigen::VectorXd& magnitudes) const;
  Eigen::MatrixXd filters_;  // bands x bins
  bool log_compressed_ = true;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_SPECTRAL_BANDS_HPP
