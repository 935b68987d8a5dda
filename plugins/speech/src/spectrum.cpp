#include "speech/spectrum.hpp"

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace cubsim::speech {
namespace {
// FFTW's planner is not thread-safe; execution of a finished plan is.
std::mutex& planner_mutex() {
  static std::mutex mutex;
  return mutex;
}
}  // namespace

struct SpectrumAnalyser::Plan {
  double* input = nullptr;
  fftw_complex* output = nullptr;
  fftw_plan plan = nullptr;
};

SpectrumAnalyser::SpectrumAnalyser(int block_size)
    : block_size_(block_size), plan_(std::make_unique<Plan>()) {
  if (block_size < 2) throw std::invalid_argument("an FFT block needs at least 2 samples");
  window_.resize(block_size);
  for (int i = 0; i < block_size; ++i)
    window_(i) = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / (block_size - 1));
  std::lock_guard lock(planner_mutex());
  plan_->input = fftw_alloc_real(static_cast<size_t>(block_size));
  plan_->output = fftw_alloc_complex(static_cast<size_t>(bins()));
  plan_->plan = fftw_plan_dft_r2c_1d(block_size, plan_->input, plan_->output, FFTW_ESTIMATE);
}

SpectrumAnalyser::~SpectrumAnalyser() {
  std::lock_guard lock(planner_mutex());
  fftw_destroy_plan(plan_->plan);
  fftw_free(plan_->input);
  fftw_free(plan_->output);
}

Eigen::VectorXd SpectrumAnalyser::magnitudes(const float* samples) {
  for (int i = 0; i < block_size_; ++i) plan_->input[i] = window_(i) * samples[i];
  fftw_execute(plan_->plan);
  Eigen::VectorXd out(bins());
  for (int k = 0; k < bins(); ++k) out(k) = std::hypot(plan_->output[k][0], plan_->output[k][1]);
  return out;
}

}  // namespace cubsim::speech
