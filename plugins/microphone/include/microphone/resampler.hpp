// Sample-rate conversion with libsamplerate's best sinc converter (band-limited, so a 22 kHz
// synthesiser voice brought down to 8 kHz does not alias).
#ifndef CUBSIM_MICROPHONE_RESAMPLER_HPP
#define CUBSIM_MICROPHONE_RESAMPLER_HPP

#include "microphone/wav_file.hpp"

namespace cubsim::audio {

Clip resample(const Clip& clip, int sample_rate);

}  // namespace cubsim::audio

#endif  // CUBSIM_MICROPHONE_RESAMPLER_HPP
