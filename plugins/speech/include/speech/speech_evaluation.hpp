// The speech experiment: train on some voices of a corpus, test only on voices never used in
// training, and measure accuracy, rejection of unknown words and of noise, accuracy in white
// noise and the recognition time.
#ifndef CUBSIM_SPEECH_SPEECH_EVALUATION_HPP
#define CUBSIM_SPEECH_SPEECH_EVALUATION_HPP

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "speech/corpus.hpp"
#include "speech/speech_trainer.hpp"
#include "speech/vocabulary.hpp"

namespace cubsim::speech {

struct VoiceSplit {
  // A voice is held out for testing when its accent or its variant is listed here.
  std::vector<std::string> test_accents = {"en-gb-x-gbcwmd", "en-029"};
  std::vector<std::string> test_variants = {"m7", "f4"};

  bool held_out(const std::string& voice) const;
};

// Beyond the thesis: the recognition rule (template weight, combined and confidence
// rejection) chosen on validation voices, training voices whose utterances the trajectory
// templates are not fitted on, so that the held-out voices are looked at only once, after
// choosing. The RNNPB is trained on them (or was, for a given model); see docs/speech.md.
struct ValidationSettings {
  // A training voice is a validation voice when its accent or its variant is listed (as the
  // held-out voices are chosen); both empty: no validation, the rule is set from the training
  // voices' own scores (combined_rejection_quantile).
  std::vector<std::string> accents, variants;
  // Instead of listed accents and variants: every training accent in turn is the validation
  // voices, its utterances scored against templates of the other accents, and the rule is
  // chosen over all of them (about as many folds as accents, each as costly as one validation).
  // Every validation voice is then of an accent the templates never heard, as the held-out
  // voices are, where listed validation voices share their variants' voices with the fitting
  // ones and are heard almost perfectly.
  bool leave_one_accent_out = false;
  bool enabled() const { return !accents.empty() || !variants.empty() || leave_one_accent_out; }
  // The rule chosen is the most accurate on the validation voices' known words among those
  // rejecting at least this share of their unknown words (or, when none does, the one that
  // rejects the most).
  double unknown_rejection = 0.90;
  // Ask that share of every validation accent's unknown words, not of all of them together: an
  // unseen accent's unknown words lie nearer the known ones, and a rule that holds in the
  // hardest validation accent carries better to unseen voices (docs/speech.md, sixth round).
  bool rejection_in_every_accent = false;
  // Once the rule is chosen, the templates are fitted again on all the training voices
  // (fitting and validation), as the RNNPB was trained on them.
  bool refit_on_all_training_voices = true;
  // Train the SOM and the RNNPB on the fitting voices alone, so that the validation voices are
  // as new to the RNNPB as to the templates (and can choose between RNNPBs).
  bool train_on_fitting_voices_only = false;
  // Template weights tried (1e6: the template distance alone, 0: the prediction error alone).
  // Up to 4 until the sixth round; 8 to 64 let the validation voices choose the templates with
  // the RNNPB as a tie-breaker (docs/speech.md, sixth round).
  std::vector<double> template_weights = {0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 64.0, 1e6};
  // Confidence cohorts tried (RecognitionSettings::confidence_cohort).
  std::vector<int> confidence_cohorts = {1};
  // Filler rejections tried when the templates hold fillers (0: none).
  std::vector<double> filler_rejections = {0.0, 0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2};
  // Beyond the thesis (the thirteenth round): instead of the thresholds, a rejection verifier
  // (RejectionVerifier) is fitted on the validation scores for every template weight and cohort
  // tried, its threshold the lowest that rejects the wanted share of the unknown words.
  bool rejection_verifier = false;
  // The verifier's ridge on its standardised inputs' weights, and whether its inputs also say
  // which word was chosen (RejectionVerifier::fit, a bias per word).
  double verifier_ridge = 0.01;
  bool verifier_word_terms = false;
};

struct EvaluationSettings {
  VoiceSplit split;
  TrainingSettings training;
  FeatureConfig features;
  // Which training utterances of a word share a PB prototype: "word" (all, as in the thesis),
  // or those of one "accent", "variant" (m1..f4), "gender" (m or f) or "voice".
  std::string prototype_groups = "word";
  // Which training utterances of a word share a template mean (TrajectoryTemplates::
  // fit_groups), the same groups as `prototype_groups`; "word" is one mean per word.
  std::string template_groups = "word";
  TemplateMetric template_metric;
  // Beyond the thesis: the template projection (TemplateProjection), fitted with the
  // templates, on the same voices: N > 0 keeps N discriminant directions, 0 drops any, -1
  // keeps the model's own (none for a model trained here).
  int template_projection = -1;
  double template_projection_regularisation = 0.01;
  // The fillers' words are classes of the projection too, so that it keeps what tells words
  // apart in general, not only the vocabulary's (the unknown words among them).
  bool template_projection_fillers = false;
  // The projection's classes: "word-steps", step t of word w (TemplateProjection::fit), or
  // "phonemes", the phoneme said at each step by the corpus's alignments (phoneme_alignment.hpp;
  // TemplateProjection::fit_labelled), so that it keeps what tells sounds apart in any word.
  std::string template_projection_classes = "word-steps";
  // The bands (trajectory_distance) under which the trajectories' bounds are measured.
  std::vector<int> bound_bands = {0};
  // Held-out voices whose accuracy is also reported apart (accuracy_listed_voices), e.g. the
  // enactive evaluation's; "ACCENT+VARIANT" stands for all its speeds and pitches.
  std::vector<std::string> listed_voices;
  ValidationSettings validation;
  // Beyond the thesis: fit filler templates from the corpus's fillers (Vocabulary::fillers) and
  // choose the filler rejection (RecognitionSettings::filler_rejection) with the rule.
  bool use_fillers = false;
  double snr_db = 10;
  int noise_clips = 20;
  // Evaluate this model instead of training one (its own features are used).
  std::filesystem::path trained_model;
  // With trained_model and validation voices: other restarts added to it as ensemble members
  // (SpeechModel::add_member); their templates are fitted as the model's are.
  std::vector<std::filesystem::path> ensemble_members;
  // With trained_model: hear without the ensemble members it was saved with (the model alone).
  bool without_members = false;
  double recognition_feedback = -1;  // >= 0: recognise with this feedback instead of the model's
  double rejection_scale = 1.0;      // multiplies the model's rejection thresholds
  double template_weight = -1;       // >= 0: RecognitionSettings::template_weight instead
  // With a template weight: the combined rejection threshold is this quantile of the training
  // utterances' combined scores (0: the two tests apart).
  double combined_rejection_quantile = 0.95;
  // When set, every utterance's word scores are written here (CSV: set, voice, right word (the
  // vocabulary's size for an unknown word), then error and template distance per word, then the
  // distance to the nearest filler, infinity without fillers) to study
  // decision rules afterwards. Sets: known, unknown (held out), training, and with validation
  // validation_known, validation_unknown (scored against the fitting voices' templates, as the
  // rule was chosen).
  std::filesystem::path scores_csv;
};

// The prototype group of a voice under `prototype_groups`; throws naming the setting when it is
// none of the above.
std::string prototype_group(const std::string& voice, const std::string& prototype_groups);

struct EvaluationReport {
  std::map<std::string, double> metrics;  // the figures reported under metrics.<instance>
  TrainingRecord record;
  std::vector<std::string> labels;
};

// Throws naming the file for a missing or corrupt WAV file, and naming the corpus when it has
// no training or no test voice for the vocabulary.
EvaluationReport evaluate_speech(const std::filesystem::path& corpus, const Vocabulary& vocabulary,
                                 const EvaluationSettings& settings, nn::Rng& rng,
                                 const std::filesystem::path& model_out = {});

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_SPEECH_EVALUATION_HPP
