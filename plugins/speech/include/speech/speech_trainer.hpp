// Training a SpeechModel from labelled utterances (thesis section 6.4.1):
//  1. the 10x10 SOM, unsupervised, 50 cycles over every training utterance's 20 spectra, with
//     the neighbourhood shrinking from half the map to half a cell;
//  2. the RNNPB (2 inputs, 2 PB, 10 context, 10 hidden, 2 outputs) by BPTT over the SOM
//     trajectories for 2,000 epochs. All utterances of one word (or, beyond the thesis, of one
//     word and one voice group) share a PB vector, which starts at (0.5, 0.5) and
//     self-organises with the weights;
//  3. the rejection thresholds, from how well the learned PBs predict the training utterances,
//     and optionally the trajectory templates (speech/trajectory_templates.hpp).
#ifndef CUBSIM_SPEECH_SPEECH_TRAINER_HPP
#define CUBSIM_SPEECH_SPEECH_TRAINER_HPP

#include <string>
#include <vector>

#include "speech/speech_model.hpp"

namespace cubsim::speech {

struct TrainingSettings {
  int som_rows = 10, som_cols = 10, som_cycles = 50;
  double som_sigma0 = 5.0, som_sigma_end = 0.5, som_eta0 = 0.5, som_eta_end = 0.01;
  int context = 10, hidden = 10, parametric_biases = 2;
  int epochs = 2000;
  double learning_rate = 0.2, momentum = 0.9;
  // A word's PB moves with the mean PB gradient of its utterances (summed over their steps)
  // times this rate: averaging over steps as well would leave the PBs near (0.5, 0.5).
  double pb_rate = 0.5;
  // The prediction fed back (speech/mixed_feedback.hpp) rises linearly from 0 to `feedback`
  // over the first `feedback_ramp` of the epochs, then stays.
  double feedback = 0.5, feedback_ramp = 0.5;
  int trajectory_units = 3;             // RecognitionSettings::trajectory_units
  bool update_after_each_word = false;  // weight steps per word instead of per epoch
  bool per_word_rejection = false;      // RecognitionSettings::word_rejection_error
  int snapshot_every = 20;              // epochs between two records of the PB vectors
  double rejection_quantile = 0.95, rejection_margin = 1.5;
  // The second rejection test (speech/trajectory_templates.hpp): a word's reach is this
  // quantile of its training utterances' distances to its mean trajectory times the margin;
  // margin 0 leaves the test out.
  double template_quantile = 0.95, template_margin = 0.0;
};

struct LabelledPatterns {
  std::string label;
  Eigen::MatrixXd patterns;  // FeatureExtractor::temporal_patterns
  // Utterances of one word and one group share one PB prototype; all groups empty: one PB per
  // word, as in the thesis.
  std::string group;
};

struct TrainingRecord {
  double som_feature_performance = 0;
  std::vector<double> epoch_error;  // mean squared prediction error per value, every epoch
  std::vector<int> snapshot_epochs;
  std::vector<std::vector<Eigen::VectorXd>> pb_snapshots;  // [snapshot][prototype]
  std::vector<size_t> prototype_words;                     // the word of each prototype
  double som_seconds = 0, rnnpb_seconds = 0;
};

struct TrainedSpeech {
  SpeechModel model;
  TrainingRecord record;
};

// Throws std::invalid_argument when a vocabulary word has no utterance or an utterance's label
// is not in `labels`.
TrainedSpeech train_speech_model(const std::vector<LabelledPatterns>& utterances,
                                 const std::vector<std::string>& labels,
                                 const FeatureConfig& features, const TrainingSettings& settings,
                                 nn::Rng& rng);

// Mean, over all patterns, of the cosine similarity between a spectrum and the weights of its
// most active unit: how faithfully the winners represent their input (the thesis's "feature
// learning performance", 92% there).
double som_feature_performance(const nn::SelfOrganisingMap& som,
                               const std::vector<LabelledPatterns>& utterances);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_SPEECH_TRAINER_HPP
