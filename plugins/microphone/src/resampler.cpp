#include "microphone/resampler.hpp"

#include <samplerate.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace cubsim::audio {

Clip resample(const Clip& clip, int sample_rate) {
  if (clip.sample_rate <= 0 || sample_rate <= 0)
    throw std::invalid_argument("resampling needs positive sample rates");
  const double ratio = static_cast<double>(sample_rate) / clip.sample_rate;
  Clip out;
  out.sample_rate = sample_rate;
  out.samples.resize(static_cast<size_t>(std::ceil(clip.samples.size() * ratio)) + 1);
  SRC_DATA data{};
  data.data_in = clip.samples.data();
  data.input_frames = static_cast<long>(clip.samples.size());
  data.data_out = out.samples.data();
  data.output_frames = static_cast<long>(out.samples.size());
  data.src_ratio = ratio;
  if (const int error = src_simple(&data, SRC_SINC_BEST_QUALITY, 1); error != 0)
    throw std::runtime_error(std::string("resampling failed: ") + src_strerror(error));
  out.samples.resize(static_cast<size_t>(data.output_frames_gen));
  return out;
}

}  // namespace cubsim::audio
