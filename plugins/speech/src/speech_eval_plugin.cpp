// The speech experiment as a plugin: when the run starts, trains on the corpus's training
// voices, evaluates on the held-out voices, writes the PB and error plot and the model into
// the output folder, reports the figures under metrics.<instance> and ends the run. With
// `model`, evaluates that trained model on the held-out voices instead of training one.
//
//   cubsim run worlds/speech_eval.world.xml --set speech_eval.corpus=DIR
//       --set speech_eval.vocabulary=words|phrases|commands --report r.json
#include <algorithm>
#include <cmath>
#include <cubsim/plugin.hpp>
#include <sstream>

#include "speech/speech_evaluation.hpp"
#include "speech/training_plot.hpp"

namespace {

class SpeechEvalPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    corpus_ = required_param<std::string>("corpus");
    vocabulary_ = param<std::string>("vocabulary", "words");
    auto& s = settings_;
    s.split.test_accents = param("test_accents", s.split.test_accents);
    s.split.test_variants = param("test_variants", s.split.test_variants);
    s.training.epochs = param("epochs", s.training.epochs);
    s.training.som_cycles = param("som_cycles", s.training.som_cycles);
    s.training.learning_rate = param("learning_rate", s.training.learning_rate);
    s.training.pb_rate = param("pb_rate", s.training.pb_rate);
    s.training.rejection_margin = param("rejection_margin", s.training.rejection_margin);
    s.training.rejection_quantile = param("rejection_quantile", s.training.rejection_quantile);
    s.training.feedback = param("feedback", s.training.feedback);
    s.training.feedback_ramp = param("feedback_ramp", s.training.feedback_ramp);
    s.training.trajectory_units = param("trajectory_units", s.training.trajectory_units);
    s.training.update_after_each_word =
        param("update_after_each_word", s.training.update_after_each_word);
    s.training.per_word_rejection = param("per_word_rejection", s.training.per_word_rejection);
    s.features.utterance_normalised =
        param("utterance_normalised", s.features.utterance_normalised);
    s.features.bands = param("bands", s.features.bands);
    s.features.pre_emphasis = param("pre_emphasis", s.features.pre_emphasis);
    s.features.analysis_window = param("analysis_window", s.features.analysis_window);
    s.features.band_scale =
        cubsim::speech::band_scale_from_name(param<std::string>("band_scale", "mel"));
    s.features.log_compressed = param("log_compressed", s.features.log_compressed);
    s.features.warps = param("warps", s.features.warps);
    s.features.warp_by_templates = param("warp_by_templates", s.features.warp_by_templates);
    s.features.template_cepstra = param("template_cepstra", s.features.template_cepstra);
    s.features.template_energy_weight =
        param("template_energy_weight", s.features.template_energy_weight);
    s.features.template_delta_weight =
        param("template_delta_weight", s.features.template_delta_weight);
    s.template_projection = param("template_projection", s.template_projection);
    s.template_projection_regularisation =
        param("template_projection_regularisation", s.template_projection_regularisation);
    s.template_projection_fillers =
        param("template_projection_fillers", s.template_projection_fillers);
    s.template_projection_classes =
        param("template_projection_classes", s.template_projection_classes);
    s.prototype_groups = param("prototypes", s.prototype_groups);
    s.training.template_margin = param("template_margin", s.training.template_margin);
    s.training.template_quantile = param("template_quantile", s.training.template_quantile);
    cubsim::speech::prototype_group("en-gb+m1-s160-p50", s.prototype_groups);  // fails early
    s.template_weight = param("template_weight", s.template_weight);
    s.template_groups = param("template_groups", s.template_groups);
    s.combined_rejection_quantile =
        param("combined_rejection_quantile", s.combined_rejection_quantile);
    s.template_metric.band = param("template_band", s.template_metric.band);
    s.template_metric.step_cap = param("template_step_cap", s.template_metric.step_cap);
    s.template_metric.neighbours = param("template_neighbours", s.template_metric.neighbours);
    s.template_metric.features = cubsim::speech::parse_template_features(
        param<std::string>("template_features", "trajectory"));
    s.without_members = param("without_members", s.without_members);
    s.template_metric.shared_reach = param("template_shared_reach", s.template_metric.shared_reach);
    s.validation.accents = param("validation_accents", s.validation.accents);
    s.validation.variants = param("validation_variants", s.validation.variants);
    s.validation.leave_one_accent_out =
        param("validation_leave_one_accent_out", s.validation.leave_one_accent_out);
    s.validation.unknown_rejection =
        param("validation_unknown_rejection", s.validation.unknown_rejection);
    s.validation.rejection_in_every_accent =
        param("validation_rejection_per_accent", s.validation.rejection_in_every_accent);
    s.validation.train_on_fitting_voices_only =
        param("validation_train_fitting_only", s.validation.train_on_fitting_voices_only);
    s.validation.confidence_cohorts.clear();
    for (const double cohort : param("validation_confidence_cohorts", std::vector<double>{1})) {
      if (!(cohort >= 1 && cohort <= 1000 && cohort == std::floor(cohort)))
        throw std::runtime_error(
            "validation_confidence_cohorts must be whole numbers from 1 to 1000, e.g. \"1 3 5\"");
      s.validation.confidence_cohorts.push_back(static_cast<int>(cohort));
    }
    s.validation.template_weights =
        param("validation_template_weights", s.validation.template_weights);
    if (s.validation.template_weights.empty() ||
        std::any_of(s.validation.template_weights.begin(), s.validation.template_weights.end(),
                    [](double w) { return !(w >= 0 && w <= 1e6); }))
      throw std::runtime_error(
          "validation_template_weights must be template weights from 0 to 1e6 (the templates "
          "alone), e.g. \"0 1 4 64 1e6\"");
    s.use_fillers = param("fillers", s.use_fillers);
    s.validation.filler_rejections =
        param("validation_filler_rejections", s.validation.filler_rejections);
    if (s.validation.filler_rejections.empty() ||
        std::any_of(s.validation.filler_rejections.begin(), s.validation.filler_rejections.end(),
                    [](double f) { return !(f >= 0 && f < 100); }))
      throw std::runtime_error(
          "validation_filler_rejections must be factors from 0 (none) to under 100, e.g. "
          "\"0 0.9 1\"");
    s.validation.rejection_verifier = param("rejection_verifier", s.validation.rejection_verifier);
    s.validation.verifier_ridge = param("rejection_verifier_ridge", s.validation.verifier_ridge);
    s.validation.verifier_word_terms =
        param("rejection_verifier_word_terms", s.validation.verifier_word_terms);
    s.snr_db = param("snr_db", s.snr_db);
    s.scores_csv = param<std::string>("scores_csv", "");
    s.trained_model = param<std::string>("model", "");
    seed_ = host().random_u64();
  }

  void start() override {
    cubsim::nn::Rng rng(seed_);
    const auto vocabulary = cubsim::speech::vocabulary(vocabulary_);
    const std::string out = host().output_dir() + "/speech_" + vocabulary_;
    const auto report =
        cubsim::speech::evaluate_speech(corpus_, vocabulary, settings_, rng, out + ".speech-model");
    if (settings_.trained_model.empty())  // a given model comes without its training record
      cubsim::speech::write_training_plot(out + ".png", report.record, report.labels,
                                          "speech, " + vocabulary_ + ": PB vectors and error");
    std::ostringstream summary;
    for (const auto& [key, value] : report.metrics) {
      host().report(key, value);
      summary << " " << key << "=" << value;
    }
    host().report_json("vocabulary", "\"" + vocabulary_ + "\"");
    host().info("speech evaluation (" + vocabulary_ + "):" + summary.str());
    host().request_stop(false, "speech evaluation finished");
  }

 private:
  std::string corpus_, vocabulary_;
  cubsim::speech::EvaluationSettings settings_;
  uint64_t seed_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(SpeechEvalPlugin, "speech_eval", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "Speech experiment: trains on some voices, tests on voices never heard")
