#include "speech/spectral_bands.hpp"

#include <cmath>
#include <stdexcept>

namespace cubsim::speech {
namespace {
double to_mel(double hz) {
  return 2595.0 * std::log10(1.0 + hz / 700.0);
}
double to_hz(double mel) {
  return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0);
}
}  // namespace

SpectralBands::SpectralBands(int bands, int block_size, int sample_rate, double low_hz,
                             double high_hz) {
  if (bands < 2 || block_size < 2 || sample_rate <= 0 || !(0 <= low_hz && low_hz < high_hz) ||
      high_hz > sample_rate / 2.0)
    throw std::invalid_argument(
        "spectral bands need >= 2 bands between 0 and half the sample rate");
  const int bins = block_size / 2 + 1;
  const double hz_per_bin = static_cast<double>(sample_rate) / block_size;
  filters_ = Eigen::MatrixXd::Zero(bands, bins);
  const double mel_low = to_mel(low_hz), mel_high = to_mel(high_hz);
  auto edge = [&](int i) { return to_hz(mel_low + (mel_high - mel_low) * i / (bands + 1)); };
  for (int band = 0; band < bands; ++band) {
    const double left = edge(band), centre = edge(band + 1), right = edge(band + 2);
    for (int bin = 0; bin < bins; ++bin) {
      const double hz = bin * hz_per_bin;
      if (hz > left && hz < centre) filters_(band, bin) = (hz - left) / (centre - left);
      if (hz >= centre && hz < right) filters_(band, bin) = (right - hz) / (right - centre);
    }
  }
}

Eigen::VectorXd SpectralBands::features(const Eigen::VectorXd& magnitudes) const {
  if (magnitudes.size() != filters_.cols())
    throw std::invalid_argument("spectrum has " + std::to_string(magnitudes.size()) +
                                " bins; the bands expect " + std::to_string(filters_.cols()));
  Eigen::VectorXd energy = filters_ * magnitudes.cwiseAbs2();
  Eigen::VectorXd log_energy = (energy.array() + 1e-8).log().matrix();
  const double mean = log_energy.mean();
  const double spread = std::sqrt((log_energy.array() - mean).square().mean());
  return ((log_energy.array() - mean) / (spread + 1e-9)).matrix();
}

}  // namespace cubsim::speech
