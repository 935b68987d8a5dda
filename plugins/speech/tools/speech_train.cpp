// speech_train: trains the speech model of one vocabulary on a corpus's training voices,
// evaluates it on the held-out voices, saves the model and the training plot, and prints the
// figures as JSON. The same experiment as worlds/speech_eval.world.xml, without the host.
//
//   speech_train --corpus DIR --vocabulary words --model words.speech-model [--plot p.png]
//   speech_train --upgrade OLD.speech-model --model NEW.speech-model   (older file versions)
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cubsim/nn/model_file.hpp>

#include "speech/speech_evaluation.hpp"
#include "speech/training_plot.hpp"

int main(int argc, char** argv) {
  CLI::App app("Trains and evaluates the speech model of one vocabulary");
  std::filesystem::path corpus, model, plot;
  std::string vocabulary_name = "words";
  cubsim::speech::EvaluationSettings settings;
  uint64_t seed = 1;
  app.add_option("--corpus", corpus, "folder of <label>__<voice>.wav files")->required();
  app.add_option("--vocabulary", vocabulary_name, "words, phrases or commands");
  app.add_option("--model", model, "where to save the trained model");
  app.add_option("--plot", plot, "where to write the PB and error plot (PNG)");
  app.add_option("--epochs", settings.training.epochs, "RNNPB epochs");
  app.add_option("--learning-rate", settings.training.learning_rate, "RNNPB learning rate");
  app.add_option("--pb-rate", settings.training.pb_rate, "PB learning rate");
  app.add_option("--feedback", settings.training.feedback,
                 "share of its own prediction the RNNPB is fed back, 0 = teacher forcing");
  app.add_option("--feedback-ramp", settings.training.feedback_ramp,
                 "share of the epochs over which the feedback rises to --feedback");
  app.add_option("--trajectory-units", settings.training.trajectory_units,
                 "SOM units whose mean position is the trajectory's (x, y); 1 = the winner");
  app.add_option("--utterance-normalised", settings.features.utterance_normalised,
                 "subtract each utterance's mean spectrum (1) or not (0)");
  app.add_option("--rejection-quantile", settings.training.rejection_quantile,
                 "quantile of the training errors the threshold starts from");
  app.add_option("--update-after-each-word", settings.training.update_after_each_word,
                 "move the weights after each word (1) or once per epoch (0)");
  app.add_option("--per-word-rejection", settings.training.per_word_rejection,
                 "one rejection threshold per word (1) or one for all (0)");
  app.add_option("--hidden", settings.training.hidden, "RNNPB hidden units (thesis 10)");
  app.add_option("--context", settings.training.context, "RNNPB context units (thesis 10)");
  app.add_option("--evaluate", settings.trained_model,
                 "evaluate this trained model instead of training one");
  app.add_option("--ensemble-members", settings.ensemble_members,
                 "with --evaluate and validation voices: other restarts whose scores are averaged "
                 "with the model's (ensemble members, beyond the thesis)")
      ->delimiter(',');
  app.add_option("--without-members", settings.without_members,
                 "with --evaluate: 1 hears with the model alone, without its ensemble members");
  app.add_option("--recognition-feedback", settings.recognition_feedback,
                 "recognise with this feedback instead of the model's");
  app.add_option("--rejection-scale", settings.rejection_scale,
                 "multiply the rejection thresholds by this before testing");
  app.add_option("--template-weight", settings.template_weight,
                 "choose the word by prediction error + this x template distance (0 = thesis)");
  app.add_option("--combined-rejection-quantile", settings.combined_rejection_quantile,
                 "with a template weight: reject above this quantile of the training "
                 "utterances' combined scores (0 = the two tests apart)");
  app.add_option(
      "--template-groups", settings.template_groups,
      "training utterances sharing a template mean: word, accent, variant, gender, voice");
  app.add_option("--template-band", settings.template_metric.band,
                 "template distance time-warped within this many steps (0 = position by position)");
  app.add_option("--template-neighbours", settings.template_metric.neighbours,
                 "template distance: mean over the word's this many nearest means");
  app.add_option("--template-step-cap", settings.template_metric.step_cap,
                 "template distance: no step counts more than one whose every value differs by "
                 "this (0 = uncapped)");
  std::string template_features = "trajectory";
  app.add_option("--template-features", template_features,
                 "what the templates compare: trajectory (the SOM trajectory), patterns (the "
                 "band patterns the SOM is fed) or cepstra (--template-cepstra of them)")
      ->check(CLI::IsMember({"trajectory", "patterns", "cepstra"}));
  app.add_option("--template-cepstra", settings.features.template_cepstra,
                 "cepstra c0.. of the band log energies the templates can compare (0 = none); "
                 "with --evaluate, added to the model's front end");
  app.add_option("--template-energy-weight", settings.features.template_energy_weight,
                 "factor on c0, the loudness, among the template cepstra");
  app.add_option("--template-delta-weight", settings.features.template_delta_weight,
                 "with a weight above 0, the template cepstra are followed by their deltas "
                 "(slopes over two patterns either side) times this weight (0 = none)");
  app.add_option("--template-projection", settings.template_projection,
                 "the templates compare N discriminant directions of their features, fitted on "
                 "the training voices (0 = none; -1 = the evaluated model's own)");
  app.add_option("--template-projection-regularisation",
                 settings.template_projection_regularisation,
                 "share of the mean within-class variance added in every direction (0 to 1)");
  app.add_option("--template-projection-fillers", settings.template_projection_fillers,
                 "1: the fillers' words are classes of the template projection too");
  app.add_option("--template-projection-classes", settings.template_projection_classes,
                 "word-steps (each step of each word) or phonemes (the phoneme said at each "
                 "step, from the corpus's .phonemes files)");
  app.add_option("--template-shared-reach", settings.template_metric.shared_reach,
                 "1: every word's template reach is the mean of the words' reaches");
  app.add_option("--validation-accents", settings.validation.accents,
                 "training voices of these accents choose the rule, as --validation-variants")
      ->delimiter(',');
  app.add_option("--validation-variants", settings.validation.variants,
                 "training voices of these variants choose the rule (weight, thresholds); "
                 "templates are fitted on the others")
      ->delimiter(',');
  app.add_option("--validation-leave-one-accent-out", settings.validation.leave_one_accent_out,
                 "1: every training accent in turn chooses the rule, scored against templates "
                 "of the other accents (instead of --validation-accents and -variants)");
  app.add_option("--validation-unknown-rejection", settings.validation.unknown_rejection,
                 "share of the validation voices' unknown words the chosen rule must reject");
  app.add_option("--validation-rejection-per-accent", settings.validation.rejection_in_every_accent,
                 "ask that share in every validation accent (1), not over all of them (0)");
  app.add_option("--validation-refit", settings.validation.refit_on_all_training_voices,
                 "after choosing the rule, fit the templates on all training voices (1) or keep "
                 "them of the fitting voices (0)");
  app.add_option("--validation-template-weights", settings.validation.template_weights,
                 "template weights tried on the validation voices")
      ->delimiter(',');
  app.add_option("--validation-confidence-cohorts", settings.validation.confidence_cohorts,
                 "confidence cohorts tried on the validation voices (1 = the runner-up alone)")
      ->delimiter(',');
  app.add_option("--fillers", settings.use_fillers,
                 "1: fit filler templates from the corpus's fillers (speech_corpus --fillers 1) "
                 "and choose the filler rejection on the validation voices");
  app.add_option("--validation-filler-rejections", settings.validation.filler_rejections,
                 "filler rejections tried on the validation voices (0 = none)")
      ->delimiter(',');
  app.add_option("--rejection-verifier", settings.validation.rejection_verifier,
                 "1: accept or reject by a logistic regression over the scores, fitted on the "
                 "validation voices, instead of the thresholds");
  app.add_option("--rejection-verifier-ridge", settings.validation.verifier_ridge,
                 "the verifier's ridge on its standardised inputs' weights (above 0)");
  app.add_option("--rejection-verifier-word-terms", settings.validation.verifier_word_terms,
                 "1: the verifier's inputs also say which word was chosen (a bias per word)");
  app.add_option("--bound-bands", settings.bound_bands,
                 "bands of the time-warped distance the trajectories' bounds are measured with")
      ->delimiter(',');
  app.add_option("--listed-voices", settings.listed_voices,
                 "held-out voices (ACCENT+VARIANT) whose accuracy is also reported apart")
      ->delimiter(',');
  app.add_option("--scores-csv", settings.scores_csv,
                 "write every utterance's word scores to this CSV");
  app.add_option("--som-cycles", settings.training.som_cycles, "SOM cycles");
  app.add_option("--bands", settings.features.bands, "spectral bands fed to the SOM");
  app.add_option("--analysis-window", settings.features.analysis_window,
                 "samples of each 1,024-sample block the FFT sees (Hann), 1024 = all");
  std::string band_scale = "mel";
  app.add_option("--band-scale", band_scale, "spacing of the spectral bands: mel or bark");
  app.add_option("--log-compressed", settings.features.log_compressed,
                 "log-compress the bands' power before standardising (1) or not (0)");
  app.add_option("--warps", settings.features.warps,
                 "frequency warps tried on each utterance (VTLN), e.g. 0.88,0.94,1,1.06,1.12")
      ->delimiter(',');
  app.add_option("--warp-by-templates", settings.features.warp_by_templates,
                 "choose a new utterance's warp by its nearest training trajectory (1) or by "
                 "the SOM's fit (0); with --evaluate, warps for a model trained without them");
  app.add_option(
      "--validation-train-fitting-only", settings.validation.train_on_fitting_voices_only,
      "train the SOM and RNNPB on the fitting voices alone (1), not the validation ones");
  app.add_option("--pre-emphasis", settings.features.pre_emphasis,
                 "y[n] = x[n] - a x[n-1] before the FFT, 0 = none");
  app.add_option("--template-margin", settings.training.template_margin,
                 "reach of the trajectory-template rejection test over its quantile, 0 = none");
  app.add_option("--template-quantile", settings.training.template_quantile,
                 "quantile of a word's training distances its reach starts from");
  app.add_option("--prototypes", settings.prototype_groups,
                 "training utterances sharing a PB: word, accent, variant, gender or voice");
  app.add_option("--rejection-margin", settings.training.rejection_margin, "threshold factor");
  app.add_option("--test-accents", settings.split.test_accents, "held-out accents")->delimiter(',');
  app.add_option("--test-variants", settings.split.test_variants, "held-out variants")
      ->delimiter(',');
  app.add_option("--seed", seed, "random seed");
  std::filesystem::path upgrade;
  app.add_option("--upgrade", upgrade,
                 "rewrite this model file of an older version as --model, unchanged otherwise");
  app.get_option("--corpus")->required(false);
  CLI11_PARSE(app, argc, argv);
  try {
    if (!upgrade.empty()) {
      if (model.empty()) throw std::invalid_argument("--upgrade needs --model, the file to write");
      cubsim::nn::save_model(model, cubsim::speech::load_speech_model(upgrade));
      return 0;
    }
    if (corpus.empty()) throw std::invalid_argument("--corpus is required");
    settings.features.band_scale = cubsim::speech::band_scale_from_name(band_scale);
    settings.template_metric.features = cubsim::speech::parse_template_features(template_features);
    cubsim::nn::Rng rng(seed);
    const auto vocabulary = cubsim::speech::vocabulary(vocabulary_name);
    const auto report = cubsim::speech::evaluate_speech(corpus, vocabulary, settings, rng, model);
    if (!plot.empty())
      cubsim::speech::write_training_plot(plot, report.record, report.labels,
                                          "speech: " + vocabulary_name);
    std::printf("{");
    const char* separator = "";
    for (const auto& [key, value] : report.metrics) {
      std::printf("%s\n  \"%s\": %.6g", separator, key.c_str(), value);
      separator = ",";
    }
    std::printf("\n}\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speech_train: %s\n", e.what());
    return 1;
  }
}
