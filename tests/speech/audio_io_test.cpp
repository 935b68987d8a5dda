#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <microphone/utterance_schedule.hpp>
#include <microphone/wav_file.hpp>
#include <numbers>

namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("cubsim_speech_" + name);
}

cubsim::audio::Clip tone(int rate, double hz, double seconds) {
  cubsim::audio::Clip clip{rate, {}};
  for (int i = 0; i < static_cast<int>(rate * seconds); ++i)
    clip.samples.push_back(0.5f *
                           static_cast<float>(std::sin(2 * std::numbers::pi * hz * i / rate)));
  return clip;
}

TEST(AudioFiles, ReadsBackAWrittenClipResampledTo8kHz) {
  const auto path = temp_file("tone22k.wav");
  cubsim::audio::write_clip(path, tone(22050, 440, 1.0));
  const auto clip = cubsim::audio::read_clip_at(path, 8000);
  EXPECT_EQ(clip.sample_rate, 8000);
  EXPECT_NEAR(static_cast<double>(clip.samples.size()), 8000, 2);
  // 440 Hz survives: count rising zero crossings in the middle second.
  int crossings = 0;
  for (size_t i = 1; i < clip.samples.size(); ++i)
    crossings += clip.samples[i - 1] < 0 && clip.samples[i] >= 0;
  EXPECT_NEAR(crossings, 440, 2);
}

TEST(AudioFiles, MissingAndCorruptFilesNameTheFile) {
  const auto missing = temp_file("no_such_file.wav");
  try {
    cubsim::audio::read_clip(missing);
    FAIL() << "a missing file was read";
  } catch (const cubsim::audio::AudioFileError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
  }
  const auto corrupt = temp_file("corrupt.wav");
  std::ofstream(corrupt) << "RIFF, but not really a sound file";
  try {
    cubsim::audio::read_clip(corrupt);
    FAIL() << "a corrupt file was read";
  } catch (const cubsim::audio::AudioFileError& e) {
    EXPECT_NE(std::string(e.what()).find(corrupt.string()), std::string::npos);
  }
}

TEST(UtteranceSchedule, PlacesUtterancesOnTheTimeLineWithSilenceAround) {
  const auto path = temp_file("burst8k.wav");
  cubsim::audio::write_clip(path, tone(8000, 500, 0.25));
  cubsim::audio::UtteranceSchedule schedule(8000);
  schedule.add(
      cubsim::audio::parse_utterance_cue("0.5:" + path.filename().string(), path.parent_path()));
  const auto before = schedule.block(0, 1024);     // 0 .. 0.128 s
  const auto during = schedule.block(4096, 1024);  // 0.512 .. 0.64 s
  auto energy = [](const std::vector<float>& b) {
    double e = 0;
    for (float s : b) e += s * s;
    return e;
  };
  EXPECT_EQ(energy(before), 0.0);
  EXPECT_GT(energy(during), 50.0);
  EXPECT_THROW(cubsim::audio::parse_utterance_cue("soon:file.wav", "."), std::invalid_argument);
  EXPECT_THROW(cubsim::audio::parse_utterance_cue("2.0", "."), std::invalid_argument);
}

}  // namespace
