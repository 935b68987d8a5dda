#include "speech/speech_trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cubsim/nn/activation.hpp>
#include <map>
#include <numeric>
#include <stdexcept>

#include "speech/mixed_feedback.hpp"
#include "speech/terminal_progress.hpp"

namespace cubsim::speech {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

nn::SelfOrganisingMap train_som(const std::vector<LabelledPatterns>& utterances,
                                const TrainingSettings& s, nn::Rng& rng) {
  const auto frames_per_cycle =
      static_cast<double>(utterances.size() * utterances[0].patterns.rows());
  const double steps = frames_per_cycle * s.som_cycles;
  // Time constants chosen so that the schedules reach their end values on the last step.
  const nn::SomSchedule schedule{s.som_sigma0, steps / std::log(s.som_sigma0 / s.som_sigma_end),
                                 s.som_eta0, steps / std::log(s.som_eta0 / s.som_eta_end)};
  nn::SelfOrganisingMap som(s.som_rows, s.som_cols, static_cast<int>(utterances[0].patterns.cols()),
                            schedule, rng, -1.0, 1.0);
  std::vector<size_t> order(utterances.size());
  std::iota(order.begin(), order.end(), 0);
  TerminalProgress progress("SOM", s.som_cycles);
  for (int cycle = 0; cycle < s.som_cycles; ++cycle) {
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t u : order)
      for (Eigen::Index t = 0; t < utterances[u].patterns.rows(); ++t)
        som.train(utterances[u].patterns.row(t).transpose());
    progress.update(cycle + 1, "cycle " + std::to_string(cycle + 1));
  }
  return som;
}

// The training trajectories by prototype: one per word, or one per word and voice group.
struct WordSequences {
  std::vector<std::vector<nn::Sequence>> by_word;  // [prototype][utterance]
  std::vector<size_t> word;                        // the word of each prototype
  size_t total = 0;
};

// One epoch with one PB per word: every word's PB moves with the mean PB gradient of its
// utterances; the weights move with the mean weight gradient of all utterances, once per epoch
// or, with `update_after_each_word`, after each word (in a new random order every epoch),
// which takes as many steps per epoch as there are words.
double train_rnnpb_epoch(nn::Rnnpb& net, const WordSequences& data,
                         std::vector<Eigen::VectorXd>& pb_internal, const TrainingSettings& s,
                         double feedback, nn::Rng& rng) {
  std::vector<Eigen::MatrixXd> total;
  double squared = 0, values = 0;
  long gathered = 0;
  const auto apply = [&] {
    for (auto& w : total) w /= static_cast<double>(gathered);
    net.cell().apply(total, s.learning_rate, s.momentum);
    total.clear();
    gathered = 0;
  };
  std::vector<size_t> order(data.by_word.size());
  std::iota(order.begin(), order.end(), 0);
  if (s.update_after_each_word) std::shuffle(order.begin(), order.end(), rng);
  for (size_t w : order) {
    const Eigen::VectorXd pb = nn::activate(nn::Activation::Sigmoid, pb_internal[w]);
    Eigen::VectorXd pb_gradient = Eigen::VectorXd::Zero(pb.size());
    for (const nn::Sequence& sequence : data.by_word[w]) {
      const nn::RnnpbGradient g = mixed_feedback_gradient(net, sequence, pb, feedback);
      squared += 2.0 * g.loss;
      values += static_cast<double>((sequence.rows() - 1) * sequence.cols());
      pb_gradient += g.pb;
      if (total.empty())
        total = g.weights;
      else
        for (size_t l = 0; l < total.size(); ++l) total[l] += g.weights[l];
      ++gathered;
    }
    const auto utterances = static_cast<double>(data.by_word[w].size());
    pb_internal[w] -= s.pb_rate / utterances *
                      pb_gradient.cwiseProduct(nn::activation_slope(nn::Activation::Sigmoid, pb));
    if (s.update_after_each_word) apply();
  }
  if (!total.empty()) apply();
  return squared / values;
}

WordSequences group_trajectories(const SpeechModel& untrained,
                                 const std::vector<LabelledPatterns>& utterances,
                                 const std::vector<std::string>& labels) {
  std::map<std::string, size_t> index;
  for (size_t w = 0; w < labels.size(); ++w) index[labels[w]] = w;
  std::map<std::pair<size_t, std::string>, size_t> prototype;
  WordSequences data;
  for (const auto& u : utterances) {
    const auto found = index.find(u.label);
    if (found == index.end())
      throw std::invalid_argument("training utterance of '" + u.label + "', not in the vocabulary");
    const auto [at, added] = prototype.try_emplace({found->second, u.group}, data.by_word.size());
    if (added) data.by_word.emplace_back(), data.word.push_back(found->second);
    data.by_word[at->second].push_back(untrained.som_trajectory(u.patterns));
    ++data.total;
  }
  for (size_t w = 0; w < labels.size(); ++w)
    if (std::find(data.word.begin(), data.word.end(), w) == data.word.end())
      throw std::invalid_argument("no training utterance of '" + labels[w] + "'");
  return data;
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(q * static_cast<double>(values.size() - 1))];
}

// From each training utterance's error under its own word's PB: one threshold for all words,
// and, with `per_word_rejection`, one per word from that word's utterances alone.
void set_rejection_thresholds(SpeechModel& model, const WordSequences& data,
                              const TrainingSettings& s) {
  std::vector<double> all, per_word;
  std::vector<std::vector<double>> errors(model.labels().size());
  for (size_t p = 0; p < data.by_word.size(); ++p)
    for (const nn::Sequence& sequence : data.by_word[p])
      errors[data.word[p]].push_back(model.prediction_error(sequence, model.prototypes()[p].pb));
  for (const auto& word_errors : errors) {
    all.insert(all.end(), word_errors.begin(), word_errors.end());
    per_word.push_back(quantile(word_errors, s.rejection_quantile) * s.rejection_margin + 1e-9);
  }
  model.recognition().rejection_error = quantile(all, s.rejection_quantile) * s.rejection_margin;
  if (s.per_word_rejection) model.recognition().word_rejection_error = per_word;
}

}  // namespace

double som_feature_performance(const nn::SelfOrganisingMap& som,
                               const std::vector<LabelledPatterns>& utterances) {
  double sum = 0;
  long count = 0;
  for (const auto& u : utterances)
    for (Eigen::Index t = 0; t < u.patterns.rows(); ++t) {
      const Eigen::VectorXd x = u.patterns.row(t).transpose();
      const Eigen::VectorXd w = som.weights().row(som.winner(x)).transpose();
      sum += x.dot(w) / (x.norm() * w.norm() + 1e-12);
      ++count;
    }
  return count ? sum / static_cast<double>(count) : 0.0;
}

TrainedSpeech train_speech_model(const std::vector<LabelledPatterns>& utterances,
                                 const std::vector<std::string>& labels,
                                 const FeatureConfig& features, const TrainingSettings& s,
                                 nn::Rng& rng) {
  if (utterances.empty() || labels.size() < 2)
    throw std::invalid_argument("speech training needs utterances of at least two words");
  TrainingRecord record;
  auto start = Clock::now();
  // The SOM hears the standardised bands alone, not the template cepstra after them.
  std::vector<LabelledPatterns> heard_by_som = utterances;
  // Copied out first: assigning a matrix a block of itself frees what the block reads.
  for (LabelledPatterns& u : heard_by_som)
    u.patterns = Eigen::MatrixXd(som_part(u.patterns, features.bands));
  nn::SelfOrganisingMap som = train_som(heard_by_som, s, rng);
  record.som_feature_performance = som_feature_performance(som, heard_by_som);
  record.som_seconds = seconds_since(start);

  start = Clock::now();
  nn::Rnnpb net({.features = 2,
                 .context = s.context,
                 .parametric_biases = s.parametric_biases,
                 .hidden = s.hidden},
                rng);
  const std::vector<Eigen::VectorXd> start_pbs(labels.size(),
                                               Eigen::VectorXd::Constant(s.parametric_biases, 0.5));
  RecognitionSettings recognition;
  recognition.feedback = s.feedback;
  recognition.trajectory_units = s.trajectory_units;
  SpeechModel model(features, std::move(som), net, labels, start_pbs, recognition);
  const WordSequences data = group_trajectories(model, utterances, labels);
  record.prototype_words = data.word;
  std::vector<Eigen::VectorXd> pb_internal(data.by_word.size(),
                                           Eigen::VectorXd::Zero(s.parametric_biases));
  TerminalProgress progress("RNNPB", s.epochs);
  auto word_pbs = [&] {
    std::vector<Eigen::VectorXd> pbs;
    for (const auto& u : pb_internal) pbs.push_back(nn::activate(nn::Activation::Sigmoid, u));
    return pbs;
  };
  for (int epoch = 0; epoch < s.epochs; ++epoch) {
    if (epoch % s.snapshot_every == 0) {
      record.snapshot_epochs.push_back(epoch);
      record.pb_snapshots.push_back(word_pbs());
    }
    const double ramp = std::max(1.0, s.feedback_ramp * s.epochs);
    const double feedback = s.feedback * std::min(1.0, epoch / ramp);
    record.epoch_error.push_back(train_rnnpb_epoch(net, data, pb_internal, s, feedback, rng));
    progress.update(epoch + 1, "error " + std::to_string(record.epoch_error.back()));
  }
  record.snapshot_epochs.push_back(s.epochs);
  record.pb_snapshots.push_back(word_pbs());
  record.rnnpb_seconds = seconds_since(start);

  const std::vector<Eigen::VectorXd> prototype_pbs = word_pbs();
  std::vector<PbPrototype> prototypes;
  std::vector<Eigen::VectorXd> mean_pbs(labels.size(), Eigen::VectorXd::Zero(s.parametric_biases));
  std::vector<double> counts(labels.size(), 0.0);
  for (size_t p = 0; p < prototype_pbs.size(); ++p) {
    prototypes.push_back({data.word[p], prototype_pbs[p]});
    mean_pbs[data.word[p]] += prototype_pbs[p];
    counts[data.word[p]] += 1;
  }
  for (size_t w = 0; w < labels.size(); ++w) mean_pbs[w] /= counts[w];
  SpeechModel trained(features, model.som(), net, labels, mean_pbs, recognition, prototypes);
  set_rejection_thresholds(trained, data, s);
  if (s.template_margin > 0) {
    std::vector<std::vector<nn::Sequence>> by_word(labels.size());
    for (size_t p = 0; p < data.by_word.size(); ++p)
      by_word[data.word[p]].insert(by_word[data.word[p]].end(), data.by_word[p].begin(),
                                   data.by_word[p].end());
    trained.templates() = TrajectoryTemplates::fit(by_word, s.template_quantile, s.template_margin);
  }
  return {std::move(trained), std::move(record)};
}

}  // namespace cubsim::speech
