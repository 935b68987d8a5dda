// Mono audio clips read from and written to sound files (libsndfile: WAV and every format it
// knows). Multi-channel files are mixed down to mono; samples are floats in [-1, 1].
#ifndef CUBSIM_MICROPHONE_WAV_FILE_HPP
#define CUBSIM_MICROPHONE_WAV_FILE_HPP

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace cubsim::audio {

struct Clip {
  int sample_rate = 0;
  std::vector<float> samples;

  double seconds() const {
    return sample_rate > 0 ? static_cast<double>(samples.size()) / sample_rate : 0.0;
  }
};

class AudioFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws AudioFileError naming the file when it is missing, unreadable or holds no samples.
Clip read_clip(const std::filesystem::path& path);
// Writes 16-bit PCM WAV.
void write_clip(const std::filesystem::path& path, const Clip& clip);
// read_clip, then resampled to `sample_rate` when the file has another rate.
Clip read_clip_at(const std::filesystem::path& path, int sample_rate);

}  // namespace cubsim::audio

#endif  // CUBSIM_MICROPHONE_WAV_FILE_HPP
