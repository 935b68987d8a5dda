#include "speech/utterance_features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cubsim::speech {
namespace {

std::vector<double> frame_energies(const std::vector<float>& samples, size_t frame) {
  std::vector<double> energies;
  for (size_t start = 0; start + frame <= samples.size(); start += frame) {
    double sum = 0;
    for (size_t i = start; i < start + frame; ++i) sum += double(samples[i]) * samples[i];
    energies.push_back(sum / static_cast<double>(frame));
  }
  return energies;
}

double quantile(std::vector<double> values, double q) {
  const auto k = static_cast<size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<ptrdiff_t>(k), values.end());
  return values[k];
}

// Every pattern minus the utterance's mean, then again zero mean and unit variance over bands.
void normalise_over_utterance(Eigen::Ref<Eigen::MatrixXd> patterns) {
  patterns.rowwise() -= patterns.colwise().mean();
  for (Eigen::Index p = 0; p < patterns.rows(); ++p) {
    auto row = patterns.row(p);
    row.array() -= row.mean();
    const double sd = std::sqrt(row.squaredNorm() / static_cast<double>(row.size()));
    if (sd > 1e-9) row /= sd;
  }
}

// Keeps the `window` samples around the block's centre, tapered by a Hann window.
void apply_analysis_window(std::vector<float>& block, int window) {
  const auto size = static_cast<int>(block.size());
  const int begin = (size - window) / 2;
  for (int i = 0; i < size; ++i) {
    const int k = i - begin;
    const double taper =
        k < 0 || k >= window ? 0.0 : 0.5 - 0.5 * std::cos(2 * std::numbers::pi * k / (window - 1));
    block[static_cast<size_t>(i)] *= static_cast<float>(taper);
  }
}

// The first `count` rows of the orthonormal DCT-II over `bands` values.
Eigen::MatrixXd cepstral_basis(int count, int bands) {
  Eigen::MatrixXd basis(count, bands);
  for (int k = 0; k < count; ++k)
    for (int n = 0; n < bands; ++n)
      basis(k, n) = std::sqrt((k == 0 ? 1.0 : 2.0) / bands) *
                    std::cos(std::numbers::pi * k * (2 * n + 1) / (2.0 * bands));
  return basis;
}

}  // namespace

double pattern_centre(const SpeechSpan& span, int pattern, int patterns) {
  const double length = static_cast<double>(span.end - span.begin);
  return static_cast<double>(span.begin) + length * (pattern + 0.5) / patterns;
}

std::optional<SpeechSpan> find_speech(const std::vector<float>& samples, int sample_rate) {
  const auto frame = static_cast<size_t>(sample_rate / 100);  // 10 ms
  const std::vector<double> energies = frame_energies(samples, frame);
  if (energies.size() < 8) return std::nullopt;
  const double peak = *std::max_element(energies.begin(), energies.end());
  const double background = quantile(energies, 0.1);
  // A word must rise well above the clip's quietest tenth; a threshold relative to the peak
  // alone would call steady noise speech.
  if (peak < 1e-7 || peak < 10 * background) return std::nullopt;
  const double threshold = std::max(0.02 * peak, 3 * background);
  size_t first = energies.size(), last = 0, loud = 0;
  for (size_t i = 0; i < energies.size(); ++i)
    if (energies[i] > threshold) {
      first = std::min(first, i), last = i;
      ++loud;
    }
  if (loud < 8) return std::nullopt;
  return SpeechSpan{first * frame, (last + 1) * frame};
}

FeatureExtractor::FeatureExtractor(const FeatureConfig& config)
    : config_(config), analyser_(config.block_size) {
  if (config.analysis_window < 32 || config.analysis_window > config.block_size)
    throw std::invalid_argument("the analysis window must be 32 to " +
                                std::to_string(config.block_size) + " samples, not " +
                                std::to_string(config.analysis_window));
  if (!(config.pre_emphasis >= 0 && config.pre_emphasis < 1))
    throw std::invalid_argument("pre-emphasis must be in [0, 1), not " +
                                std::to_string(config.pre_emphasis));
  if (config.template_cepstra < 0 || config.template_cepstra > config.bands)
    throw std::invalid_argument("template cepstra must be 0 to the " +
                                std::to_string(config.bands) + " bands, not " +
                                std::to_string(config.template_cepstra));
  if (!(config.template_energy_weight > 0 && config.template_energy_weight < 1000))
    throw std::invalid_argument(
        "the template energy weight must be above 0 (and below 1000), not " +
        std::to_string(config.template_energy_weight));
  if (!(config.template_delta_weight >= 0 && config.template_delta_weight < 1000))
    throw std::invalid_argument(
        "the template delta weight must be 0 (no deltas) to under 1000, "
        "not " +
        std::to_string(config.template_delta_weight));
  if (config.template_delta_weight > 0 && config.template_cepstra == 0)
    throw std::invalid_argument(
        "delta cepstra (a template delta weight above 0) need template cepstra");
  cepstral_basis_ = cepstral_basis(config.template_cepstra, config.bands);
  warps_ = config.warps.empty() ? std::vector<double>{1.0} : config.warps;
  for (const double warp : warps_) {
    bands_.emplace_back(config.bands, config.block_size, config.sample_rate, 100, 3800,
                        BandLayout{config.band_scale, warp, config.log_compressed});
    if (std::abs(warp - 1) < std::abs(warps_[neutral_] - 1)) neutral_ = bands_.size() - 1;
  }
}

Eigen::MatrixXd delta_coefficients(const Eigen::MatrixXd& rows) {
  const Eigen::Index n = rows.rows();
  Eigen::MatrixXd deltas = Eigen::MatrixXd::Zero(n, rows.cols());
  const auto at = [&](Eigen::Index t) { return rows.row(std::clamp<Eigen::Index>(t, 0, n - 1)); };
  // d_t = sum_k k (x_{t+k} - x_{t-k}) / (2 sum_k k^2), k = 1, 2.
  for (Eigen::Index t = 0; t < n; ++t)
    deltas.row(t) = ((at(t + 1) - at(t - 1)) + 2 * (at(t + 2) - at(t - 2))) / 10.0;
  return deltas;
}

std::vector<Eigen::MatrixXd> FeatureExtractor::patterns_per_warp(const std::vector<float>& samples,
                                                                 bool every_warp) {
  const std::optional<SpeechSpan> span = find_speech(samples, config_.sample_rate);
  if (!span) return {};
  const int block = config_.block_size;
  std::vector<float> padded(static_cast<size_t>(block), 0.0f);
  std::vector<Eigen::MatrixXd> per_warp(every_warp ? warps_.size() : 1,
                                        Eigen::MatrixXd(config_.patterns, config_.columns()));
  const int bands = config_.bands;
  const bool cepstra = config_.template_cepstra > 0;
  for (int p = 0; p < config_.patterns; ++p) {
    const double centre = pattern_centre(*span, p, config_.patterns);
    const auto start = static_cast<long long>(std::llround(centre)) - block / 2;
    for (int i = 0; i < block; ++i) {
      const long long at = start + i;
      const bool inside = at >= 0 && at < static_cast<long long>(samples.size());
      padded[static_cast<size_t>(i)] = inside ? samples[static_cast<size_t>(at)] : 0.0f;
    }
    if (config_.analysis_window < block) apply_analysis_window(padded, config_.analysis_window);
    if (config_.pre_emphasis > 0)
      for (int i = block - 1; i > 0; --i)
        padded[static_cast<size_t>(i)] -=
            static_cast<float>(config_.pre_emphasis) * padded[static_cast<size_t>(i - 1)];
    const Eigen::VectorXd magnitudes = analyser_.magnitudes(padded.data());
    for (size_t w = 0; w < per_warp.size(); ++w) {
      const SpectralBands& heard_by = bands_[every_warp ? w : neutral_];
      per_warp[w].row(p).head(bands) = heard_by.features(magnitudes).transpose();
      if (cepstra)
        per_warp[w].row(p).segment(bands, config_.template_cepstra) =
            (cepstral_basis_ * heard_by.log_energies(magnitudes)).transpose();
    }
  }
  for (Eigen::MatrixXd& patterns : per_warp) {
    if (config_.utterance_normalised) normalise_over_utterance(patterns.leftCols(bands));
    if (!cepstra) continue;
    auto c = patterns.middleCols(bands, config_.template_cepstra);
    c.rowwise() -= c.colwise().mean();
    c.col(0) *= config_.template_energy_weight;
    if (config_.template_delta_weight > 0)
      patterns.rightCols(config_.template_cepstra) =
          config_.template_delta_weight * delta_coefficients(c);
  }
  return per_warp;
}

std::vector<double> FeatureExtractor::pattern_times(const std::vector<float>& samples) const {
  const std::optional<SpeechSpan> span = find_speech(samples, config_.sample_rate);
  std::vector<double> times;
  for (int p = 0; span && p < config_.patterns; ++p)
    times.push_back(pattern_centre(*span, p, config_.patterns) / config_.sample_rate);
  return times;
}

std::optional<Eigen::MatrixXd> FeatureExtractor::temporal_patterns(
    const std::vector<float>& samples) {
  const bool choosing = warps_.size() > 1 && criterion_;
  std::vector<Eigen::MatrixXd> per_warp = patterns_per_warp(samples, choosing);
  if (per_warp.empty()) return std::nullopt;
  size_t best = 0;
  if (choosing) {
    double best_fit = criterion_(per_warp[0]);
    for (size_t w = 1; w < per_warp.size(); ++w)
      if (const double fit = criterion_(per_warp[w]); fit < best_fit) best_fit = fit, best = w;
  }
  last_warp_ = warps_[choosing ? best : neutral_];
  return std::move(per_warp[best]);
}

}  // namespace cubsim::speech
