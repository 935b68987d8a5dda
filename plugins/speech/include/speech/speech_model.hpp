// A trained speech recogniser: the spectral features, the 10x10 SOM that turns each of an
// utterance's 20 spectra into the (x, y) of its most active unit, the RNNPB over those
// trajectories, and one learned PB vector per word of the vocabulary.
//
// Recognition keeps every weight fixed: the PB of the new trajectory is inferred (published
// as /speech/pb), and the word whose learned PB predicts the trajectory best is the answer. A
// word may have several learned PBs (prototypes, one per group of training voices); the
// best-predicting prototype names the word. An utterance is rejected (unknown word or noise)
// when there is no speech in it, or when even the chosen prototype predicts the trajectory
// worse than `rejection_error`, a threshold set from utterances of known voices.
#ifndef CUBSIM_SPEECH_SPEECH_MODEL_HPP
#define CUBSIM_SPEECH_SPEECH_MODEL_HPP

#include <cubsim/nn/rnnpb.hpp>
#include <cubsim/nn/som.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "speech/rejection_verifier.hpp"
#include "speech/template_projection.hpp"
#include "speech/trajectory_templates.hpp"
#include "speech/utterance_features.hpp"

namespace cubsim::speech {

struct Recognition {
  bool rejected = true;
  bool rejected_by_error = true;  // no speech, or the prediction error above its threshold
  std::string label;  // the best-predicting word, also when rejected (empty without speech)
  std::string nearest_pb_label;  // the word whose PB is nearest the inferred PB
  double confidence = 0;         // 1 - best / second-best prediction error, 0 when rejected
  Eigen::VectorXd pb;            // the inferred PB (empty without speech)
  double prediction_error = 0;   // mean squared error under the chosen word's PB
  // The trajectory's distance to the chosen word's mean over that word's reach
  // (TrajectoryTemplates); 0 when the model has no templates.
  double template_distance = 0;
  // Rejected because a filler lies nearer (RecognitionSettings::filler_rejection).
  bool rejected_by_filler = false;
};

struct RecognitionSettings {
  int iterations = 30;  // PB inference steps, from the best-predicting word's PB
  double pb_rate = 2.0;
  double rejection_error = 1.0;
  // How much of its own prediction the RNNPB is fed back (speech/mixed_feedback.hpp), as in
  // the last epochs of training.
  double feedback = 0.0;
  // The trajectory's (x, y) is the mean position of the `trajectory_units` units nearest the
  // spectrum, weighted by closeness; 1 is the thesis's most active unit alone.
  int trajectory_units = 1;
  // When set, one threshold per word (from its own training utterances' errors): the answer is
  // the word whose PB predicts best relative to its threshold, rejected when above it.
  std::vector<double> word_rejection_error;
  // Beyond the thesis: the word is chosen by its prediction error over the rejection threshold
  // plus this weight times the trajectory's distance to the word's mean trajectory over its
  // reach (TrajectoryTemplates); 0 is the thesis's rule, the prediction error alone.
  double template_weight = 0.0;
  // With a template weight: an utterance is rejected when the chosen word's combined score is
  // above this (a quantile of the training utterances' own), instead of by the two tests
  // apart; 0 keeps the two tests.
  double combined_rejection = 0.0;
  // Beyond the thesis (file version 6): an utterance is also rejected when the chosen word's
  // combined score is not clearly below the runner-up's, when 1 - best / second-best (the
  // published confidence) is below this; 0 leaves the test out. Unseen voices lie further from
  // every word than training voices do, so an absolute threshold set on training voices rejects
  // their known words; how much better the best word fits than the next one varies less.
  double confidence_rejection = 0.0;
  // Beyond the thesis (file version 7): the confidence is 1 - best / the mean of the next
  // `confidence_cohort` words' scores; 1 is the runner-up alone. A known word of an unfamiliar
  // voice lies far from every word, yet clearly nearer its own than the cohort's; an unknown
  // word lies about as far from several.
  int confidence_cohort = 1;
  // Beyond the thesis (file version 11): with filler templates (TrajectoryTemplates::
  // set_fillers), an utterance is also rejected when this times its distance to the nearest
  // filler is below its distance to the chosen word; 1 rejects whatever lies nearer a filler, a
  // smaller factor rejects more; 0 leaves the test out. A threshold on the distance alone cannot
  // tell an unknown word from a known word in an unfamiliar voice, both far from every word; the
  // fillers say where other words lie.
  double filler_rejection = 0.0;
  // Beyond the thesis (file version 13): when fitted, it alone accepts or rejects the chosen
  // word (RejectionVerifier), from the chosen word's scores, its margins over the runner-up and
  // the cohort, and the nearest filler; the thresholds above are then left out.
  RejectionVerifier verifier;
};

// How well one word explains a trajectory: its best prototype's prediction error over the
// rejection threshold, and the trajectory's distance to its mean over its reach.
struct WordScore {
  double error = 0, template_distance = 0;
  double combined(double template_weight) const {
    // 0 x infinity (a trajectory of another length) would be NaN.
    return template_weight > 0 ? error + template_weight * template_distance : error;
  }
};

// 1 - the best word's combined score over the mean of the next `cohort` words' scores (the
// published confidence; RecognitionSettings::confidence_cohort).
double confidence_of(const std::vector<WordScore>& scores, double template_weight, size_t best,
                     int cohort);

// What these scores say about the chosen word `best` under a template weight and confidence
// cohort, with the distance to the nearest filler (infinity without fillers).
RecognitionEvidence evidence_of(const std::vector<WordScore>& scores, double template_weight,
                                size_t best, int cohort, double filler_distance);

// One learned PB vector and the word it stands for.
struct PbPrototype {
  size_t word = 0;
  Eigen::VectorXd pb;
};

class SpeechModel {
 public:
  static constexpr const char* kKind = "speech.model";
  // Version 3 added the prototypes, the pre-emphasis and the templates, version 4 the analysis
  // window, version 5 the template weight, version 6 the templates' time-warped distance and
  // the confidence rejection, version 7 the band scale, the log compression and the frequency
  // warps, version 8 the ensemble members, version 9 the templates' features (SOM trajectory
  // or band patterns), version 10 the template cepstra, version 11 the filler templates and
  // the filler rejection, version 12 the template projection, version 13 the rejection
  // verifier, version 14 the delta cepstra, version 15 the verifier's terms per word, version
  // 16 the templates' step cap; older files (from version 2) still load.
  static constexpr uint32_t kVersion = 16;
  static constexpr uint32_t kOldestVersion = 2;

  // `prototypes` empty: each word's PB is its only prototype.
  SpeechModel(FeatureConfig features, nn::SelfOrganisingMap som, nn::Rnnpb rnnpb,
              std::vector<std::string> labels, std::vector<Eigen::VectorXd> word_pbs,
              RecognitionSettings recognition, std::vector<PbPrototype> prototypes = {});

  // The trajectory of the most active SOM units, coordinates scaled into [0.1, 0.9].
  nn::Sequence som_trajectory(const Eigen::MatrixXd& patterns) const;
  // What the templates compare for these patterns (TemplateMetric::features): the SOM
  // trajectory, the band patterns themselves, or their cepstra; band patterns and cepstra
  // through the template projection, when there is one.
  nn::Sequence template_input(const Eigen::MatrixXd& patterns) const;
  // The same under other template features (when templates are fitted anew).
  nn::Sequence template_input(const Eigen::MatrixXd& patterns, TemplateFeatures features) const;
  // Beyond the thesis (file version 12): the linear map of the band patterns or cepstra the
  // templates compare (none by default). Templates fitted before a change of it no longer
  // fit: refit them after setting it.
  const TemplateProjection& template_projection() const { return template_projection_; }
  void set_template_projection(TemplateProjection projection) {
    template_projection_ = std::move(projection);
  }
  Recognition recognise_patterns(const Eigen::MatrixXd& patterns) const;
  Recognition recognise(const std::optional<Eigen::MatrixXd>& patterns) const;
  // One score per word, in the order of labels(), of this model alone.
  std::vector<WordScore> word_scores(const Eigen::MatrixXd& patterns) const;
  // The scores the word is chosen by: this model's, averaged with every member's on its own SOM
  // trajectory of the same patterns (without members, this model's alone).
  std::vector<WordScore> ensemble_word_scores(const Eigen::MatrixXd& patterns) const;

  // Beyond the thesis (file version 8): other restarts of the same vocabulary and front end
  // (their own SOM, RNNPB and templates) whose normalised prediction errors and template
  // distances are averaged with this model's to choose and reject the word; the PB (and
  // /speech/pb) stays this model's. Throws naming the mismatch for a member of another
  // vocabulary or front end, or one with members of its own.
  void add_member(SpeechModel member);
  const std::vector<SpeechModel>& members() const { return members_; }
  std::vector<SpeechModel>& members() { return members_; }
  // The warp criteria of FeatureExtractor::choose_warp_by (holding copies, so they outlive
  // the model): the mean distance of the patterns to their nearest SOM units, or the
  // trajectory's smallest template distance to any word. warp_criterion() is the one the
  // model hears new voices with (FeatureConfig::warp_by_templates).
  FeatureExtractor::WarpCriterion som_fit_criterion() const;
  FeatureExtractor::WarpCriterion template_fit_criterion() const;
  FeatureExtractor::WarpCriterion warp_criterion() const;
  // Mean squared error of the trajectory's prediction under one PB.
  double prediction_error(const nn::Sequence& trajectory, const Eigen::VectorXd& pb) const;

  const FeatureConfig& features() const { return features_; }
  // Frequency warps for new utterances (FeatureConfig::warps); throws outside (0.8, 1.25).
  void set_warps(std::vector<double> warps, bool by_templates);
  // Template cepstra for new utterances and templates (FeatureConfig::template_cepstra); the
  // SOM and RNNPB hear as before; a delta weight above 0 adds delta cepstra
  // (FeatureConfig::template_delta_weight). Throws for more cepstra than bands, an energy weight
  // not above 0 or deltas without cepstra.
  void set_template_cepstra(int cepstra, double energy_weight, double delta_weight = 0);
  const nn::SelfOrganisingMap& som() const { return som_; }
  const nn::Rnnpb& rnnpb() const { return rnnpb_; }
  const std::vector<std::string>& labels() const { return labels_; }
  // One PB per word (the mean of its prototypes): what /speech/pb is read against.
  const std::vector<Eigen::VectorXd>& word_pbs() const { return word_pbs_; }
  const std::vector<PbPrototype>& prototypes() const { return prototypes_; }
  // The second rejection test; empty (passes everything) unless set.
  TrajectoryTemplates& templates() { return templates_; }
  const TrajectoryTemplates& templates() const { return templates_; }
  RecognitionSettings& recognition() { return recognition_; }
  const RecognitionSettings& recognition() const { return recognition_; }

  void save(StateWriter& out) const;
  static SpeechModel load(StateReader& in);

 private:
  // The best-predicting prototype of every word, and its error over the threshold.
  std::vector<std::pair<const PbPrototype*, double>> best_prototypes(
      const nn::Sequence& trajectory) const;
  double rejection_threshold(size_t word) const;

  FeatureConfig features_;
  nn::SelfOrganisingMap som_;
  nn::Rnnpb rnnpb_;
  std::vector<std::string> labels_;
  std::vector<Eigen::VectorXd> word_pbs_;
  RecognitionSettings recognition_;
  std::vector<PbPrototype> prototypes_;
  TrajectoryTemplates templates_;
  TemplateProjection template_projection_;
  std::vector<SpeechModel> members_;
};

// The rejection threshold on the combined score (RecognitionSettings::combined_rejection):
// the `quantile` of the chosen word's combined score over these (known) utterances' patterns.
double combined_score_quantile(const SpeechModel& model, const std::vector<Eigen::MatrixXd>& known,
                               double quantile);

// Loads a model file of any version from kOldestVersion to kVersion; throws nn::ModelFileError
// naming the file and what to do otherwise.
SpeechModel load_speech_model(const std::filesystem::path& path);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_SPEECH_MODEL_HPP
