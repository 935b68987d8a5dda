// The microphone plugin: a continuous 8 kHz audio stream on /audio/in in blocks of 1,024
// samples, made of the utterances a world file or --set schedules, silence in between. The
// utterances are WAV files (`utterances`) or text spoken by espeak-ng when the run starts
// (`say`, see speech/spoken_cue.hpp).
//
// The stream follows the simulation clock, not the plugin's rate: every step publishes all the
// blocks that have been completely "recorded" by then, so a listener sees every block in order
// as long as it steps at least as often as blocks arrive (about 7.8 per second).
#include <cmath>
#include <cubsim/plugin.hpp>

#include "microphone/utterance_schedule.hpp"
#include "speech/espeak_synthesiser.hpp"
#include "speech/spoken_cue.hpp"

namespace {

class MicrophonePlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    const int sample_rate = param<int>("sample_rate", 8000);
    block_size_ = param<int>("block", 1024);
    if (sample_rate <= 0 || block_size_ <= 0)
      throw std::runtime_error("parameters 'sample_rate' and 'block' must be positive");
    const std::filesystem::path folder = param<std::string>("folder", ".");
    schedule_.emplace(sample_rate);
    for (const std::string& text : param<std::vector<std::string>>("utterances", {}))
      schedule_->add(cubsim::audio::parse_utterance_cue(text, folder));
    schedule_spoken(param<std::string>("say", ""));
    audio_ = output<cubsim::Audio>(param<std::string>("port", "/audio/in"));
  }

  void start() override {
    for (const auto& utterance : schedule_->utterances())
      host().info("at t = " + std::to_string(utterance.cue.start_time) + " s: " + utterance.source +
                  " (" + std::to_string(utterance.clip.seconds()) + " s)");
  }

  void step(double sim_time, double /*dt*/) override {
    const auto recorded = static_cast<int64_t>(std::floor(sim_time * schedule_->sample_rate()));
    while (next_sample_ + block_size_ <= recorded) {
      cubsim::Audio block;
      block.sample_rate = static_cast<uint32_t>(schedule_->sample_rate());
      block.samples = schedule_->block(next_sample_, block_size_);
      audio_.publish(block);
      next_sample_ += block_size_;
      ++blocks_published_;
    }
  }

  std::vector<uint8_t> save_state() override {
    cubsim::StateWriter out("microphone", 1);
    out.put(next_sample_);
    out.put(blocks_published_);
    return out.bytes();
  }

  void load_state(const std::vector<uint8_t>& bytes) override {
    cubsim::StateReader in(bytes, "microphone", 1, 1);
    next_sample_ = in.get<int64_t>();
    blocks_published_ = in.get<int64_t>();
  }

  void stop() override {
    host().report("blocks_published", static_cast<double>(blocks_published_));
    host().report("utterances", static_cast<double>(schedule_->utterances().size()));
  }

 private:
  // Synthesised once, before the run: espeak-ng takes tens of milliseconds per phrase, too
  // long to spend inside a tick.
  void schedule_spoken(const std::string& say) {
    std::vector<cubsim::speech::SpokenCue> cues;
    try {
      cues = cubsim::speech::parse_spoken_cues(say);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("parameter 'say': ") + e.what());
    }
    if (cues.empty()) return;
    try {
      cubsim::speech::EspeakSynthesiser synthesiser;
      for (const auto& cue : cues)
        schedule_->add(cue.start_time, synthesiser.say(cue.text, cue.voice),
                       "say '" + cue.text + "' (" + cue.voice.name() + ")");
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string("parameter 'say': ") + e.what());
    }
  }

  std::optional<cubsim::audio::UtteranceSchedule> schedule_;
  int block_size_ = 1024;
  cubsim::Output<cubsim::Audio> audio_;
  int64_t next_sample_ = 0;
  int64_t blocks_published_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(
    MicrophonePlugin, "microphone", "1.0.0", CUBSIM_KIND_SENSOR,
    "Scheduled WAV files or spoken text as an 8 kHz stream of 1,024-sample blocks on /audio/in")
