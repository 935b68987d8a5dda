#include "speech/speech_model.hpp"

#include <algorithm>
#include <cubsim/nn/model_file.hpp>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "speech/mixed_feedback.hpp"

namespace cubsim::speech {

SpeechModel::SpeechModel(FeatureConfig features, nn::SelfOrganisingMap som, nn::Rnnpb rnnpb,
                         std::vector<std::string> labels, std::vector<Eigen::VectorXd> word_pbs,
                         RecognitionSettings recognition, std::vector<PbPrototype> prototypes)
    : features_(features),
      som_(std::move(som)),
      rnnpb_(std::move(rnnpb)),
      labels_(std::move(labels)),
      word_pbs_(std::move(word_pbs)),
      recognition_(recognition),
      prototypes_(std::move(prototypes)) {
  if (labels_.size() != word_pbs_.size() || labels_.size() < 2)
    throw std::invalid_argument("a speech model needs at least two words, each with its PB");
  if (prototypes_.empty())
    for (size_t w = 0; w < labels_.size(); ++w) prototypes_.push_back({w, word_pbs_[w]});
  for (const PbPrototype& p : prototypes_)
    if (p.word >= labels_.size() || p.pb.size() != word_pbs_[0].size())
      throw std::invalid_argument("a speech model's PB prototype names no word or has a bad size");
  const auto& thresholds = recognition_.word_rejection_error;
  if (!(recognition_.rejection_error > 0) ||
      (!thresholds.empty() && thresholds.size() != labels_.size()) ||
      std::any_of(thresholds.begin(), thresholds.end(), [](double t) { return !(t > 0); }))
    throw std::invalid_argument("a speech model needs positive rejection thresholds");
  if (!(recognition_.template_weight >= 0) || !(recognition_.combined_rejection >= 0))
    throw std::invalid_argument(
        "a speech model's template weight and combined rejection must be 0 or more");
  if (!(recognition_.confidence_rejection >= 0 && recognition_.confidence_rejection < 1))
    throw std::invalid_argument("a speech model's confidence rejection must be in [0, 1)");
  if (!(recognition_.filler_rejection >= 0 && recognition_.filler_rejection < 100))
    throw std::invalid_argument(
        "a speech model's filler rejection must be 0 (none) or a factor under 100");
}

nn::Sequence SpeechModel::som_trajectory(const Eigen::MatrixXd& patterns) const {
  nn::Sequence trajectory(patterns.rows(), 2);
  const auto scale = [](double cell, int cells) { return 0.1 + 0.8 * cell / double(cells - 1); };
  const int units = std::clamp(recognition_.trajectory_units, 1, som_.neurons());
  std::vector<int> order(static_cast<size_t>(som_.neurons()));
  for (Eigen::Index t = 0; t < patterns.rows(); ++t) {
    const Eigen::VectorXd distances =
        som_.distances(som_part(patterns, features_.bands).row(t).transpose());
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + units, order.end(),
                      [&](int a, int b) { return distances(a) < distances(b); });
    double col = 0, row = 0, total = 0;
    for (int k = 0; k < units; ++k) {
      const int unit = order[static_cast<size_t>(k)];
      const double weight = 1.0 / (distances(unit) * distances(unit) + 1e-9);
      col += weight * som_.col_of(unit), row += weight * som_.row_of(unit), total += weight;
    }
    trajectory(t, 0) = scale(col / total, som_.cols());
    trajectory(t, 1) = scale(row / total, som_.rows());
  }
  return trajectory;
}

nn::Sequence SpeechModel::template_input(const Eigen::MatrixXd& patterns) const {
  return template_input(patterns, templates_.metric().features);
}

nn::Sequence SpeechModel::template_input(const Eigen::MatrixXd& patterns,
                                         TemplateFeatures features) const {
  switch (features) {
    case TemplateFeatures::BandPatterns:
      return template_projection_.apply(som_part(patterns, features_.bands));
    case TemplateFeatures::Cepstra:
      if (patterns.cols() == features_.bands)
        throw std::invalid_argument(
            "cepstral templates need patterns with template cepstra (FeatureConfig::"
            "template_cepstra)");
      return template_projection_.apply(cepstra_part(patterns, features_.bands));
    case TemplateFeatures::SomTrajectory:
      break;
  }
  return som_trajectory(patterns);
}

void SpeechModel::set_template_cepstra(int cepstra, double energy_weight, double delta_weight) {
  FeatureConfig changed = features_;
  changed.template_cepstra = cepstra;
  changed.template_energy_weight = energy_weight;
  changed.template_delta_weight = delta_weight;
  FeatureExtractor{changed};  // throws for a bad count or weight
  features_ = changed;
}

void SpeechModel::set_warps(std::vector<double> warps, bool by_templates) {
  for (const double w : warps)
    if (!(w > 0.8 && w < 1.25))
      throw std::invalid_argument("a frequency warp must be between 0.8 and 1.25, not " +
                                  std::to_string(w));
  features_.warps = std::move(warps);
  features_.warp_by_templates = by_templates;
}

namespace {

// The mean combined score of the `cohort` best words after `best`.
double cohort_mean(const std::vector<WordScore>& scores, double template_weight, size_t best,
                   int cohort) {
  std::vector<double> others;
  for (size_t w = 0; w < scores.size(); ++w)
    if (w != best) others.push_back(scores[w].combined(template_weight));
  const auto n = static_cast<size_t>(std::clamp<int>(cohort, 1, static_cast<int>(others.size())));
  std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(n), others.end());
  return std::accumulate(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(n), 0.0) /
         static_cast<double>(n);
}

}  // namespace

double confidence_of(const std::vector<WordScore>& scores, double template_weight, size_t best,
                     int cohort) {
  return 1.0 - scores[best].combined(template_weight) /
                   (cohort_mean(scores, template_weight, best, cohort) + 1e-12);
}

RecognitionEvidence evidence_of(const std::vector<WordScore>& scores, double template_weight,
                                size_t best, int cohort, double filler_distance) {
  RecognitionEvidence e;
  e.chosen = scores[best].combined(template_weight);
  e.runner_up = std::numeric_limits<double>::infinity();
  for (size_t w = 0; w < scores.size(); ++w)
    if (w != best) e.runner_up = std::min(e.runner_up, scores[w].combined(template_weight));
  e.cohort = cohort_mean(scores, template_weight, best, cohort);
  e.template_distance = scores[best].template_distance;
  e.filler_distance = filler_distance;
  e.error = scores[best].error;
  e.word = static_cast<int>(best);
  return e;
}

FeatureExtractor::WarpCriterion SpeechModel::warp_criterion() const {
  return features_.warp_by_templates && !templates_.empty() ? template_fit_criterion()
                                                            : som_fit_criterion();
}

FeatureExtractor::WarpCriterion SpeechModel::template_fit_criterion() const {
  // With members, the warp is the one whose trajectories lie nearest a word on average over
  // the models, one warp for the whole ensemble.
  return [model = std::make_shared<const SpeechModel>(*this)](const Eigen::MatrixXd& patterns) {
    std::vector<double> distance(model->labels().size(), 0.0);
    const auto add = [&](const SpeechModel& m) {
      const nn::Sequence heard = m.template_input(patterns);
      for (size_t w = 0; w < distance.size(); ++w)
        distance[w] += m.templates().relative_distance(heard, w);
    };
    add(*model);
    for (const SpeechModel& member : model->members()) add(member);
    return *std::min_element(distance.begin(), distance.end()) /
           static_cast<double>(model->members().size() + 1);
  };
}

FeatureExtractor::WarpCriterion SpeechModel::som_fit_criterion() const {
  return [som = som_, bands = features_.bands](const Eigen::MatrixXd& patterns) {
    double sum = 0;
    for (Eigen::Index t = 0; t < patterns.rows(); ++t)
      sum += som.distances(som_part(patterns, bands).row(t).transpose()).minCoeff();
    return sum / static_cast<double>(patterns.rows());
  };
}

double SpeechModel::prediction_error(const nn::Sequence& trajectory,
                                     const Eigen::VectorXd& pb) const {
  return mixed_feedback_error(rnnpb_, trajectory, pb, recognition_.feedback);
}

std::vector<std::pair<const PbPrototype*, double>> SpeechModel::best_prototypes(
    const nn::Sequence& trajectory) const {
  // Scores are errors relative to the rejection threshold, the word's own when there is one.
  std::vector<std::pair<const PbPrototype*, double>> best(
      labels_.size(), {nullptr, std::numeric_limits<double>::infinity()});
  for (const PbPrototype& p : prototypes_) {
    const double score = prediction_error(trajectory, p.pb) / rejection_threshold(p.word);
    if (score < best[p.word].second) best[p.word] = {&p, score};
  }
  return best;
}

std::vector<WordScore> SpeechModel::ensemble_word_scores(const Eigen::MatrixXd& patterns) const {
  std::vector<WordScore> scores = word_scores(patterns);
  if (members_.empty()) return scores;
  for (const SpeechModel& member : members_) {
    const std::vector<WordScore> theirs = member.word_scores(patterns);
    for (size_t w = 0; w < scores.size(); ++w)
      scores[w].error += theirs[w].error,
          scores[w].template_distance += theirs[w].template_distance;
  }
  const double models = static_cast<double>(members_.size() + 1);
  for (WordScore& score : scores) score.error /= models, score.template_distance /= models;
  return scores;
}

void SpeechModel::add_member(SpeechModel member) {
  const FeatureConfig& a = features_;
  const FeatureConfig& b = member.features();
  const bool same_front_end =
      a.sample_rate == b.sample_rate && a.block_size == b.block_size && a.patterns == b.patterns &&
      a.bands == b.bands && a.utterance_normalised == b.utterance_normalised &&
      a.pre_emphasis == b.pre_emphasis && a.analysis_window == b.analysis_window &&
      a.band_scale == b.band_scale && a.log_compressed == b.log_compressed && a.warps == b.warps &&
      a.template_cepstra == b.template_cepstra &&
      a.template_energy_weight == b.template_energy_weight &&
      a.template_delta_weight == b.template_delta_weight;
  if (member.labels() != labels_)
    throw std::invalid_argument("an ensemble member must know the same words in the same order");
  if (!same_front_end)
    throw std::invalid_argument(
        "an ensemble member must hear with the same front end (sample rate, bands, analysis "
        "window, warps, normalisation) as the model");
  if (!member.members().empty())
    throw std::invalid_argument("an ensemble member cannot have members of its own");
  members_.push_back(std::move(member));
}

std::vector<WordScore> SpeechModel::word_scores(const Eigen::MatrixXd& patterns) const {
  const nn::Sequence trajectory = som_trajectory(patterns);
  const auto best = best_prototypes(trajectory);
  const nn::Sequence heard = template_input(patterns);
  std::vector<WordScore> scores(labels_.size());
  for (size_t w = 0; w < labels_.size(); ++w)
    scores[w] = {best[w].second, templates_.relative_distance(heard, w)};
  return scores;
}

double SpeechModel::rejection_threshold(size_t word) const {
  return recognition_.word_rejection_error.empty() ? recognition_.rejection_error
                                                   : recognition_.word_rejection_error[word];
}

Recognition SpeechModel::recognise_patterns(const Eigen::MatrixXd& patterns) const {
  const nn::Sequence trajectory = som_trajectory(patterns);
  // The word is the one whose learned PB (or prototype) predicts the trajectory best.
  // Gradient descent on the PB from (0.5, 0.5) often stops in a local minimum between words;
  // started from the best prototype it settles in that word's basin, which gives /speech/pb
  // its meaning.
  const auto best = best_prototypes(trajectory);
  const std::vector<WordScore> scores = ensemble_word_scores(patterns);
  const double weight = recognition_.template_weight;
  size_t word = 0;
  for (size_t w = 1; w < scores.size(); ++w)
    if (scores[w].combined(weight) < scores[word].combined(weight)) word = w;
  double second = std::numeric_limits<double>::infinity();
  for (size_t w = 0; w < scores.size(); ++w)
    if (w != word) second = std::min(second, scores[w].combined(weight));
  Recognition result;
  result.label = labels_[word];
  result.pb = infer_pb(rnnpb_, trajectory, best[word].first->pb, recognition_.iterations,
                       recognition_.pb_rate, recognition_.feedback);
  double nearest = std::numeric_limits<double>::infinity();
  for (const PbPrototype& p : prototypes_)
    if (const double d = (p.pb - result.pb).norm(); d < nearest)
      nearest = d, result.nearest_pb_label = labels_[p.word];
  result.prediction_error = best[word].second * rejection_threshold(word);
  result.template_distance = scores[word].template_distance;
  if (recognition_.combined_rejection > 0) {
    result.rejected_by_error = scores[word].combined(weight) > recognition_.combined_rejection;
    result.rejected = result.rejected_by_error;
  } else {
    result.rejected_by_error = scores[word].error > 1.0;
    result.rejected = result.rejected_by_error || result.template_distance > 1.0;
  }
  const double confidence = confidence_of(scores, weight, word, recognition_.confidence_cohort);
  if (!recognition_.verifier.empty()) {
    const double filler = templates_.filler_distance(template_input(patterns));
    result.rejected_by_error = false;
    result.rejected = !recognition_.verifier.accepts(
        evidence_of(scores, weight, word, recognition_.confidence_cohort, filler));
    result.confidence = result.rejected ? 0.0 : confidence;
    return result;
  }
  if (recognition_.filler_rejection > 0 && templates_.has_fillers() &&
      recognition_.filler_rejection * templates_.filler_distance(template_input(patterns)) <
          result.template_distance)
    result.rejected = result.rejected_by_filler = true;
  if (recognition_.confidence_rejection > 0 && confidence < recognition_.confidence_rejection)
    result.rejected = true;
  result.confidence = result.rejected ? 0.0 : confidence;
  return result;
}

Recognition SpeechModel::recognise(const std::optional<Eigen::MatrixXd>& patterns) const {
  if (!patterns) return {};
  return recognise_patterns(*patterns);
}

void SpeechModel::save(StateWriter& out) const {
  out.put(static_cast<int32_t>(features_.sample_rate));
  out.put(static_cast<int32_t>(features_.block_size));
  out.put(static_cast<int32_t>(features_.patterns));
  out.put(static_cast<int32_t>(features_.bands));
  out.put(static_cast<int32_t>(features_.utterance_normalised));
  som_.save(out);
  rnnpb_.save(out);
  out.put(static_cast<uint64_t>(labels_.size()));
  for (size_t w = 0; w < labels_.size(); ++w) {
    out.put(labels_[w]);
    out.put(std::vector<double>(word_pbs_[w].data(), word_pbs_[w].data() + word_pbs_[w].size()));
  }
  out.put(static_cast<int32_t>(recognition_.iterations));
  out.put(recognition_.pb_rate);
  out.put(recognition_.rejection_error);
  out.put(recognition_.feedback);
  out.put(static_cast<int32_t>(recognition_.trajectory_units));
  out.put(recognition_.word_rejection_error);
  out.put(features_.pre_emphasis);
  out.put(static_cast<uint64_t>(prototypes_.size()));
  for (const PbPrototype& p : prototypes_) {
    out.put(static_cast<uint64_t>(p.word));
    out.put(std::vector<double>(p.pb.data(), p.pb.data() + p.pb.size()));
  }
  templates_.save(out);
  out.put(static_cast<int32_t>(features_.analysis_window));
  out.put(recognition_.template_weight);
  out.put(recognition_.combined_rejection);
  out.put(recognition_.confidence_rejection);
  out.put(static_cast<int32_t>(features_.band_scale));
  out.put(static_cast<int32_t>(features_.log_compressed));
  out.put(features_.warps);
  out.put(static_cast<int32_t>(features_.warp_by_templates));
  out.put(static_cast<int32_t>(recognition_.confidence_cohort));
  out.put(static_cast<uint64_t>(members_.size()));
  for (const SpeechModel& member : members_) member.save(out);
  out.put(static_cast<int32_t>(features_.template_cepstra));
  out.put(features_.template_energy_weight);
  out.put(recognition_.filler_rejection);
  template_projection_.save(out);
  recognition_.verifier.save(out);
  out.put(features_.template_delta_weight);
}

SpeechModel SpeechModel::load(StateReader& in) {
  FeatureConfig features;
  features.sample_rate = in.get<int32_t>();
  features.block_size = in.get<int32_t>();
  features.patterns = in.get<int32_t>();
  features.bands = in.get<int32_t>();
  features.utterance_normalised = in.get<int32_t>() != 0;
  nn::SelfOrganisingMap som = nn::SelfOrganisingMap::load(in);
  nn::Rnnpb rnnpb = nn::Rnnpb::load(in);
  const auto words = in.get<uint64_t>();
  if (words > 100000) throw std::runtime_error("implausible number of words in a speech model");
  std::vector<std::string> labels;
  std::vector<Eigen::VectorXd> pbs;
  for (uint64_t w = 0; w < words; ++w) {
    labels.push_back(in.get<std::string>());
    const std::vector<double> pb = in.get_vector<double>();
    pbs.push_back(
        Eigen::Map<const Eigen::VectorXd>(pb.data(), static_cast<Eigen::Index>(pb.size())));
  }
  RecognitionSettings recognition;
  recognition.iterations = in.get<int32_t>();
  recognition.pb_rate = in.get<double>();
  recognition.rejection_error = in.get<double>();
  recognition.feedback = in.get<double>();
  recognition.trajectory_units = in.get<int32_t>();
  recognition.word_rejection_error = in.get_vector<double>();
  if (!recognition.word_rejection_error.empty() && recognition.word_rejection_error.size() != words)
    throw std::runtime_error("a speech model needs one rejection threshold per word or none");
  if (!(recognition.feedback >= 0 && recognition.feedback <= 1) || recognition.trajectory_units < 1)
    throw std::runtime_error("implausible recognition settings in a speech model");
  std::vector<PbPrototype> prototypes;
  TrajectoryTemplates templates;
  if (in.version() >= 3) {
    features.pre_emphasis = in.get<double>();
    const auto count = in.get<uint64_t>();
    if (count > 1000000) throw std::runtime_error("implausible number of PB prototypes");
    for (uint64_t k = 0; k < count; ++k) {
      PbPrototype p;
      p.word = static_cast<size_t>(in.get<uint64_t>());
      const std::vector<double> pb = in.get_vector<double>();
      p.pb = Eigen::Map<const Eigen::VectorXd>(pb.data(), static_cast<Eigen::Index>(pb.size()));
      prototypes.push_back(std::move(p));
    }
    templates = TrajectoryTemplates::load(in);
  }
  if (in.version() >= 4) features.analysis_window = in.get<int32_t>();
  if (in.version() >= 5) {
    recognition.template_weight = in.get<double>();
    recognition.combined_rejection = in.get<double>();
  }
  if (in.version() >= 6) recognition.confidence_rejection = in.get<double>();
  if (in.version() >= 7) {
    const auto scale = in.get<int32_t>();
    if (scale != 0 && scale != 1) throw std::runtime_error("unknown band scale in a speech model");
    features.band_scale = static_cast<BandScale>(scale);
    features.log_compressed = in.get<int32_t>() != 0;
    features.warps = in.get_vector<double>();
    if (features.warps.size() > 100 || std::any_of(features.warps.begin(), features.warps.end(),
                                                   [](double w) { return !(w > 0.8 && w < 1.25); }))
      throw std::runtime_error("implausible frequency warps in a speech model (0.8 to 1.25)");
    features.warp_by_templates = in.get<int32_t>() != 0;
    recognition.confidence_cohort = in.get<int32_t>();
    if (recognition.confidence_cohort < 1 || recognition.confidence_cohort > 1000)
      throw std::runtime_error("implausible confidence cohort in a speech model");
  }
  if (!(recognition.confidence_rejection >= 0 && recognition.confidence_rejection < 1))
    throw std::runtime_error("implausible confidence rejection in a speech model");
  if (!(recognition.template_weight >= 0 && recognition.template_weight < 1e7) ||
      !(recognition.combined_rejection >= 0))
    throw std::runtime_error("implausible template weight or combined rejection in a speech model");
  if (features.analysis_window < 32 || features.analysis_window > features.block_size)
    throw std::runtime_error("implausible analysis window in a speech model");
  if (!(features.pre_emphasis >= 0 && features.pre_emphasis < 1))
    throw std::runtime_error("implausible pre-emphasis in a speech model");
  SpeechModel model(features, std::move(som), std::move(rnnpb), std::move(labels), std::move(pbs),
                    recognition, std::move(prototypes));
  model.templates() = std::move(templates);
  std::vector<SpeechModel> members;
  if (in.version() >= 8) {
    const auto count = in.get<uint64_t>();
    if (count > 64) throw std::runtime_error("implausible number of ensemble members");
    for (uint64_t m = 0; m < count; ++m) members.push_back(SpeechModel::load(in));
  }
  if (in.version() >= 10) {
    const auto cepstra = in.get<int32_t>();
    const auto weight = in.get<double>();
    try {
      model.set_template_cepstra(cepstra, weight);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("implausible template cepstra: ") + e.what());
    }
  }
  if (in.version() >= 11) {
    const auto filler_rejection = in.get<double>();
    if (!(filler_rejection >= 0 && filler_rejection < 100))
      throw std::runtime_error("implausible filler rejection in a speech model");
    model.recognition().filler_rejection = filler_rejection;
  }
  if (in.version() >= 12) model.set_template_projection(TemplateProjection::load(in));
  if (in.version() >= 13) model.recognition().verifier = RejectionVerifier::load(in);
  if (in.version() >= 14) {
    const auto delta_weight = in.get<double>();
    const FeatureConfig& f = model.features();
    try {
      model.set_template_cepstra(f.template_cepstra, f.template_energy_weight, delta_weight);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("implausible delta cepstra: ") + e.what());
    }
  }
  if (const TemplateProjection& p = model.template_projection(); !p.empty()) {
    const TemplateFeatures compared = model.templates().metric().features;
    const FeatureConfig& heard = model.features();
    const int expected = compared == TemplateFeatures::Cepstra        ? heard.template_columns()
                         : compared == TemplateFeatures::BandPatterns ? heard.bands
                                                                      : -1;
    if (p.input_columns() != expected)
      throw std::runtime_error("a template projection that does not fit the templates' features");
  }
  if (model.templates().metric().features == TemplateFeatures::Cepstra &&
      model.features().template_cepstra == 0)
    throw std::runtime_error("cepstral templates without template cepstra");
  for (SpeechModel& member : members) {
    try {
      model.add_member(std::move(member));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
  }
  return model;
}

double combined_score_quantile(const SpeechModel& model, const std::vector<Eigen::MatrixXd>& known,
                               double quantile) {
  if (known.empty() || !(quantile > 0 && quantile <= 1))
    throw std::invalid_argument(
        "the combined rejection needs known utterances and a quantile in (0, 1]");
  const double weight = model.recognition().template_weight;
  std::vector<double> best;
  for (const Eigen::MatrixXd& patterns : known) {
    const std::vector<WordScore> scores = model.word_scores(patterns);
    best.push_back(std::min_element(scores.begin(), scores.end(), [&](auto& a, auto& b) {
                     return a.combined(weight) < b.combined(weight);
                   })->combined(weight));
  }
  std::sort(best.begin(), best.end());
  const auto at = static_cast<size_t>(quantile * double(best.size() - 1));
  return best[at];
}

SpeechModel load_speech_model(const std::filesystem::path& path) {
  const std::vector<uint8_t> payload = nn::read_model_file(path);
  try {
    StateReader in(payload, SpeechModel::kKind, SpeechModel::kOldestVersion, SpeechModel::kVersion);
    SpeechModel model = SpeechModel::load(in);
    if (!in.at_end()) throw std::runtime_error("unexpected bytes after the model");
    return model;
  } catch (const std::exception& e) {
    throw nn::ModelFileError(path.string() + ": cannot load a speech model: " + e.what() +
                             "; retrain it with speech_train or point to the right file");
  }
}

}  // namespace cubsim::speech
