// Magnitude spectrum of one block of audio (FFTW, real to complex), Hann-windowed so that the
// block's edges do not smear energy over the whole spectrum.
#ifndef CUBSIM_SPEECH_SPECTRUM_HPP
#define CUBSIM_SPEECH_SPECTRUM_HPP

#include <Eigen/Dense>
#include <memory>

namespace cubsim::speech {

class SpectrumAnalyser {
 public:
  explicit SpectrumAnalyser(int block_size = 1024);
  ~SpectrumAnalyser();
  SpectrumAnalyser(const SpectrumAnalyser&) = delete;
  SpectrumAnalyser& operator=(const SpectrumAnalyser&) = delete;

  // |X(k)| for k = 0 .. block_size / 2 of `block_size` samples starting at `samples`.
  Eigen::VectorXd magnitudes(const float* samples);

  int block_size() const { return block_size_; }
  int bins() const { return block_size_ / 2 + 1; }

 private:
  struct Plan;
  int block_size_;
  Eigen::VectorXd window_;
  std::unique_ptr<Plan> plan_;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_SPECTRUM_HPP
