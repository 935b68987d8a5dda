// The speech plugin: listens to /audio/in, cuts the stream into utterances by their loudness,
// recognises each with a trained model (a file written by speech_train or speech_eval) and
// publishes the inferred PB vector on /speech/pb and the word on /speech/word as
// {"word": "...", "confidence": c} (word "" when rejected as unknown or noise).
#include <cmath>
#include <cubsim/nn/model_file.hpp>
#include <cubsim/plugin.hpp>
#include <optional>

#include "speech/speech_model.hpp"
#include "speech/utterance_segmenter.hpp"

namespace {

class SpeechPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    model_.emplace(cubsim::speech::load_speech_model(required_param<std::string>("model")));
    extractor_.emplace(model_->features());
    extractor_->choose_warp_by(model_->warp_criterion());
    const double loudness = param<double>("loudness", 0.01);
    const int closing_quiet_blocks = param<int>("closing_quiet_blocks", 2);
    const double longest = param<double>("longest_utterance", 6.0);
    if (!(loudness > 0) || closing_quiet_blocks < 1 || !(longest > 0))
      throw std::runtime_error(
          "parameters 'loudness' (RMS), 'closing_quiet_blocks' and 'longest_utterance' (s) must "
          "be positive");
    segmenter_.emplace(loudness, closing_quiet_blocks,
                       static_cast<size_t>(longest * model_->features().sample_rate));
    audio_ = input<cubsim::Audio>(param<std::string>("audio", "/audio/in"));
    pb_ = output<cubsim::Vector>("/speech/pb");
    word_ = output<cubsim::Text>("/speech/word");
  }

  void step(double /*sim_time*/, double /*dt*/) override {
    while (auto block = audio_.take_new())
      if (auto utterance = segmenter_->feed(block->payload.samples)) recognise(*utterance);
  }

  void stop() override {
    host().report("utterances", static_cast<double>(utterances_));
    host().report("recognised", static_cast<double>(recognised_));
  }

 private:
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
  std::optional<cubsim::speech::UtteranceSegmenter> segmenter_;
  cubsim::Input<cubsim::Audio> audio_;
  cubsim::Output<cubsim::Vector> pb_;
  cubsim::Output<cubsim::Text> word_;
  long utterances_ = 0, recognised_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(SpeechPlugin, "speech", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Hears words on /audio/in: FFT, SOM, RNNPB; publishes /speech/pb and /speech/word")
