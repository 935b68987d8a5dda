#include "microphone/wav_file.hpp"

#include <sndfile.h>

#include <memory>
#include <string>

#include "microphone/resampler.hpp"

namespace cubsim::audio {
namespace {

struct SndfileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};
using SndfileHandle = std::unique_ptr<SNDFILE, SndfileCloser>;

}  // namespace

Clip read_clip(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw AudioFileError(path.string() + ": no such sound file");
  SF_INFO info{};
  SndfileHandle file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file)
    throw AudioFileError(path.string() + ": not a readable sound file (" + sf_strerror(nullptr) +
                         ")");
  if (info.frames <= 0 || info.channels <= 0 || info.samplerate <= 0)
    throw AudioFileError(path.string() + ": the sound file holds no samples");
  std::vector<float> interleaved(static_cast<size_t>(info.frames) * info.channels);
  const sf_count_t read = sf_readf_float(file.get(), interleaved.data(), info.frames);
  if (read <= 0) throw AudioFileError(path.string() + ": cannot read the samples (truncated?)");
  Clip clip;
  clip.sample_rate = info.samplerate;
  clip.samples.resize(static_cast<size_t>(read));
  // Mixing down by averaging keeps a stereo recording of one voice at the same level.
  for (sf_count_t frame = 0; frame < read; ++frame) {
    float sum = 0;
    for (int channel = 0; channel < info.channels; ++channel)
      sum += interleaved[static_cast<size_t>(frame * info.channels + channel)];
    clip.samples[static_cast<size_t>(frame)] = sum / static_cast<float>(info.channels);
  }
  return clip;
}

void write_clip(const std::filesystem::path& path, const Clip& clip) {
  SF_INFO info{};
  info.samplerate = clip.sample_rate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SndfileHandle file(sf_open(path.c_str(), SFM_WRITE, &info));
  if (!file)
    throw AudioFileError(path.string() + ": cannot create the sound file (" + sf_strerror(nullptr) +
                         ")");
  const auto count = static_cast<sf_count_t>(clip.samples.size());
  if (sf_writef_float(file.get(), clip.samples.data(), count) != count)
    throw AudioFileError(path.string() + ": cannot write the samples (disk full?)");
}

Clip read_clip_at(const std::filesystem::path& path, int sample_rate) {
  Clip clip = read_clip(path);
  return clip.sample_rate == sample_rate ? clip : resample(clip, sample_rate);
}

}  // namespace cubsim::audio
