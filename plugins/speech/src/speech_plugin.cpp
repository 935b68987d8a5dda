// The speech plugin: listens to /audio/in, cuts the stream into utterances by their energy,
// recognises each with a trained model (a file written by speech_train or speech_eval) and
// publishes the inferred PB vector on /speech/pb and the word on /speech/word as
// {"word": "...", "confidence": c} (word "" when rejected as unknown or noise).
#include <cmath>
#include <cubsim/nn/model_file.hpp>
#include <cubsim/plugin.hpp>
#include <optional>

#include "speech/speech_model.hpp"

namespace {

class SpeechPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    model_.emplace(
        cubsim::nn::load_model<cubsim::speech::SpeechModel>(required_param<std::string>("model")));
    extractor_.emplace(model_->features());
    loudness_ = param<double>("loudness", 0.01);
    audio_ = input<cubsim::Audio>(param<std::string>("audio", "/audio/in"));
    pb_ = output<cubsim::Vector>("/speech/pb");
    word_ = output<cubsim::Text>("/speech/word");
  }

  void step(double /*sim_time*/, double /*dt*/) override {
    while (auto block = audio_.take_new()) listen(block->payload.samples);
  }

  void stop() override {
    host().report("utterances", static_cast<double>(utterances_));
    host().report("recognised", static_cast<double>(recognised_));
  }

 private:
  // A block louder than `loudness` (RMS) opens or extends an utterance; the first quiet block
  // after it closes it.
  void listen(const std::vector<float>& samples) {
    double power = 0;
    for (float s : samples) power += double(s) * s;
    const bool loud = std::sqrt(power / std::max<size_t>(samples.size(), 1)) > loudness_;
    if (loud || !heard_.empty()) heard_.insert(heard_.end(), samples.begin(), samples.end());
    if (!loud && !heard_.empty()) {
      recognise(heard_);
      heard_.clear();
    }
  }

  void recognise(const std::vector<float>& samples) {
    ++utterances_;
    const auto r = model_->recognise(extractor_->temporal_patterns(samples));
    if (r.pb.size() > 0) pb_.publish({{r.pb(0), r.pb(1)}, {"pb1", "pb2"}});
    const std::string word = r.rejected ? "" : r.label;
    recognised_ += !r.rejected;
    word_.publish(
        {"{\"word\": \"" + word + "\", \"confidence\": " + std::to_string(r.confidence) + "}"});
    host().info("heard '" + (r.rejected ? "(unknown)" : r.label) + "'");
  }

  std::optional<cubsim::speech::SpeechModel> model_;
  std::optional<cubsim::speech::FeatureExtractor> extractor_;
  double loudness_ = 0.01;
  cubsim::Input<cubsim::Audio> audio_;
  cubsim::Output<cubsim::Vector> pb_;
  cubsim::Output<cubsim::Text> word_;
  std::vector<float> heard_;
  long utterances_ = 0, recognised_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(SpeechPlugin, "speech", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Hears words on /audio/in: FFT, SOM, RNNPB; publishes /speech/pb and /speech/word")
