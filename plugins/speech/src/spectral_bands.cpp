#include "speech/spectral_bands.hpp"

#include <cmath>
#include <stdexcept>

namespace cubsim::speech {
namespace {
double to_mel(double hz) {
  return 2595.0 * std::log10(1.0 + hz / 700.0);
}
double from_mel(double mel) {
  return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0);
}
// Traunmüller's form, invertible in closed form.
double to_bark(double hz) {
  return 26.81 * hz / (1960.0 + hz) - 0.53;
}
double from_bark(double bark) {
  return 1960.0 * (bark + 0.53) / (26.28 - bark);
}

double to_scale(BandScale scale, double hz) {
  return scale == BandScale::Mel ? to_mel(hz) : to_bark(hz);
}
double from_scale(BandScale scale, double value) {
  return scale == BandScale::Mel ? from_mel(value) : from_bark(value);
}

// Where on the physical axis the normalised frequency `hz` lies under the warp.
double unwarped(double hz, double warp, double high_hz) {
  const double knee = 0.8 * high_hz;
  if (hz <= knee) return hz / warp;
  return knee / warp + (hz - knee) * (high_hz - knee / warp) / (high_hz - knee);
}
}  // namespace

BandScale band_scale_from_name(const std::string& name) {
  if (name == "mel") return BandScale::Mel;
  if (name == "bark") return BandScale::Bark;
  throw std::invalid_argument("band scale '" + name + "': use mel or bark");
}

SpectralBands::SpectralBands(int bands, int block_size, int sample_rate, double low_hz,
                             double high_hz, BandLayout layout)
    : log_compressed_(layout.log_compressed) {
  if (bands < 2 || block_size < 2 || sample_rate <= 0 || !(0 <= low_hz && low_hz < high_hz) ||
      high_hz > sample_rate / 2.0)
    throw std::invalid_argument(
        "spectral bands need >= 2 bands between 0 and half the sample rate");
  if (!(layout.warp > 0.8 && layout.warp < 1.25))
    throw std::invalid_argument("a frequency warp must be between 0.8 and 1.25, not " +
                                std::to_string(layout.warp));
  const int bins = block_size / 2 + 1;
  const double hz_per_bin = static_cast<double>(sample_rate) / block_size;
  filters_ = Eigen::MatrixXd::Zero(bands, bins);
  const double low = to_scale(layout.scale, low_hz), high = to_scale(layout.scale, high_hz);
  auto edge = [&](int i) {
    const double normalised = from_scale(layout.scale, low + (high - low) * i / (bands + 1));
    return unwarped(normalised, layout.warp, high_hz);
  };
  for (int band = 0; band < bands; ++band) {
    const double left = edge(band), centre = edge(band + 1), right = edge(band + 2);
    for (int bin = 0; bin < bins; ++bin) {
      const double hz = bin * hz_per_bin;
      if (hz > left && hz < centre) filters_(band, bin) = (hz - left) / (centre - left);
      if (hz >= centre && hz < right) filters_(band, bin) = (right - hz) / (right - centre);
    }
  }
}

Eigen::VectorXd SpectralBands::band_energies(const Eigen::VectorXd& magnitudes) const {
  if (magnitudes.size() != filters_.cols())
    throw std::invalid_argument("spectrum has " + std::to_string(magnitudes.size()) +
                                " bins; the bands expect " + std::to_string(filters_.cols()));
  return filters_ * magnitudes.cwiseAbs2();
}

Eigen::VectorXd SpectralBands::log_energies(const Eigen::VectorXd& magnitudes) const {
  return (band_energies(magnitudes).array() + 1e-8).log().matrix();
}

Eigen::VectorXd SpectralBands::features(const Eigen::VectorXd& magnitudes) const {
  const Eigen::VectorXd level =
      log_compressed_ ? log_energies(magnitudes) : band_energies(magnitudes);
  const double mean = level.mean();
  const double spread = std::sqrt((level.array() - mean).square().mean());
  return ((level.array() - mean) / (spread + 1e-9)).matrix();
}

}  // namespace cubsim::speech
