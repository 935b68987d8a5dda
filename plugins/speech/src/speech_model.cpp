#include "speech/speech_model.hpp"

#include <limits>
#include <stdexcept>

namespace cubsim::speech {

SpeechModel::SpeechModel(FeatureConfig features, nn::SelfOrganisingMap som, nn::Rnnpb rnnpb,
                         std::vector<std::string> labels, std::vector<Eigen::VectorXd> word_pbs,
                         RecognitionSettings recognition)
    : features_(features),
      som_(std::move(som)),
      rnnpb_(std::move(rnnpb)),
      labels_(std::move(labels)),
      word_pbs_(std::move(word_pbs)),
      recognition_(recognition) {
  if (labels_.size() != word_pbs_.size() || labels_.size() < 2)
    throw std::invalid_argument("a speech model needs at least two words, each with its PB");
}

nn::Sequence SpeechModel::som_trajectory(const Eigen::MatrixXd& patterns) const {
  nn::Sequence trajectory(patterns.rows(), 2);
  const auto scale = [](int cell, int cells) { return 0.1 + 0.8 * cell / double(cells - 1); };
  for (Eigen::Index t = 0; t < patterns.rows(); ++t) {
    const int unit = som_.winner(patterns.row(t).transpose());
    trajectory(t, 0) = scale(som_.col_of(unit), som_.cols());
    trajectory(t, 1) = scale(som_.row_of(unit), som_.rows());
  }
  return trajectory;
}

Recognition SpeechModel::recognise_patterns(const Eigen::MatrixXd& patterns) const {
  const nn::Sequence trajectory = som_trajectory(patterns);
  Recognition result;
  result.pb = rnnpb_.recognise(trajectory, recognition_.iterations, recognition_.pb_rate);
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t w = 0; w < word_pbs_.size(); ++w)
    if (const double d = (word_pbs_[w] - result.pb).norm(); d < nearest)
      nearest = d, result.nearest_pb_label = labels_[w];
  // The word is the one whose PB predicts the trajectory best: gradient descent on the PB from
  // (0.5, 0.5) often stops in a local minimum between words, the learned PBs do not.
  double best = std::numeric_limits<double>::infinity(), second = best;
  for (size_t w = 0; w < word_pbs_.size(); ++w) {
    const double error = rnnpb_.prediction_error(trajectory, word_pbs_[w]);
    if (error < best)
      second = best, best = error, result.label = labels_[w];
    else if (error < second)
      second = error;
  }
  result.prediction_error = best;
  result.rejected = best > recognition_.rejection_error;
  result.confidence = result.rejected ? 0.0 : 1.0 - best / (second + 1e-12);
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
}

SpeechModel SpeechModel::load(StateReader& in) {
  FeatureConfig features;
  features.sample_rate = in.get<int32_t>();
  features.block_size = in.get<int32_t>();
  features.patterns = in.get<int32_t>();
  features.bands = in.get<int32_t>();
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
  return {features,          std::move(som), std::move(rnnpb),
          std::move(labels), std::move(pbs), recognition};
}

}  // namespace cubsim::speech
