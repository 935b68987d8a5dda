#include "speech/rejection_verifier.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace cubsim::speech {
namespace {

double log_of(double x) {
  return std::log(std::max(x, 1e-12));
}

// The inputs of every piece of evidence that has them, with their labels (1 to accept).
Eigen::MatrixXd stacked(const std::vector<RecognitionEvidence>& accept,
                        const std::vector<RecognitionEvidence>& reject,
                        const std::function<Eigen::VectorXd(const RecognitionEvidence&)>& inputs,
                        Eigen::VectorXd& target) {
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> labels;
  for (const auto* set : {&accept, &reject})
    for (const RecognitionEvidence& e : *set)
      if (Eigen::VectorXd f = inputs(e); f.size()) {
        rows.push_back(std::move(f));
        labels.push_back(set == &accept ? 1.0 : 0.0);
      }
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : rows[0].size());
  for (size_t r = 0; r < rows.size(); ++r) x.row(static_cast<Eigen::Index>(r)) = rows[r];
  target =
      Eigen::Map<const Eigen::VectorXd>(labels.data(), static_cast<Eigen::Index>(labels.size()));
  return x;
}

// The most words a verifier keeps a term for.
constexpr int kMostWords = 1000;

}  // namespace

Eigen::VectorXd RecognitionEvidence::features() const {
  if (!std::isfinite(chosen) || !std::isfinite(runner_up) || !std::isfinite(cohort) ||
      !std::isfinite(template_distance) || !std::isfinite(error))
    return {};
  Eigen::VectorXd f(RejectionVerifier::kFeatures);
  f << log_of(chosen), log_of(chosen) - log_of(runner_up), log_of(chosen) - log_of(cohort),
      std::isfinite(filler_distance) ? log_of(template_distance) - log_of(filler_distance) : 0.0,
      log_of(template_distance), log_of(error);
  return f;
}

Eigen::VectorXd RejectionVerifier::inputs(const RecognitionEvidence& evidence) const {
  Eigen::VectorXd f = evidence.features();
  if (words_ == 0 || f.size() == 0) return f;
  if (evidence.word < 0 || evidence.word >= words_) return {};
  Eigen::VectorXd with_word = Eigen::VectorXd::Zero(kFeatures + words_);
  with_word.head(kFeatures) = f;
  with_word(kFeatures + evidence.word) = 1;
  return with_word;
}

RejectionVerifier RejectionVerifier::fit(const std::vector<RecognitionEvidence>& accept,
                                         const std::vector<RecognitionEvidence>& reject,
                                         double ridge, int words) {
  if (!(ridge > 0 && ridge < 1e6))
    throw std::invalid_argument("a rejection verifier's ridge must be above 0 (and below 1e6)");
  if (words < 0 || words > kMostWords)
    throw std::invalid_argument("a rejection verifier keeps terms for 0 to " +
                                std::to_string(kMostWords) + " words, not " +
                                std::to_string(words));
  RejectionVerifier v;
  v.words_ = words;
  const int n = kFeatures + words;
  Eigen::VectorXd y;
  const Eigen::MatrixXd x = stacked(
      accept, reject, [&v](const RecognitionEvidence& e) { return v.inputs(e); }, y);
  if (y.size() == 0 || y.sum() == 0 || y.sum() == static_cast<double>(y.size()))
    throw std::invalid_argument(
        "a rejection verifier needs known words heard right and unknown words to tell apart");
  v.mean_ = x.colwise().mean().transpose();
  v.scale_ = ((x.rowwise() - v.mean_.transpose()).array().square().colwise().mean().sqrt() + 1e-9)
                 .matrix()
                 .transpose();
  Eigen::MatrixXd z(x.rows(), n + 1);
  z.leftCols(n) =
      ((x.rowwise() - v.mean_.transpose()).array().rowwise() / v.scale_.transpose().array())
          .matrix();
  z.col(n).setOnes();
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(n + 1);
  Eigen::VectorXd penalty = Eigen::VectorXd::Constant(n + 1, ridge);
  penalty(n) = 1e-9;  // the bias is not shrunk
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Eigen::ArrayXd p = 1.0 / (1.0 + (-(z * beta)).array().exp());
    const Eigen::VectorXd gradient =
        z.transpose() * (p - y.array()).matrix() + penalty.cwiseProduct(beta);
    Eigen::MatrixXd hessian = z.transpose() * (z.array().colwise() * (p * (1 - p))).matrix();
    hessian.diagonal() += penalty;
    const Eigen::VectorXd step = hessian.ldlt().solve(gradient);
    if (!step.allFinite()) throw std::invalid_argument("the rejection verifier's fit diverged");
    beta -= step;
    if (step.norm() < 1e-10 * (1 + beta.norm())) break;
  }
  v.weights_ = beta.head(n);
  v.bias_ = beta(n);
  return v;
}

double RejectionVerifier::log_odds(const RecognitionEvidence& evidence) const {
  const Eigen::VectorXd f = inputs(evidence);
  if (f.size() == 0) return -std::numeric_limits<double>::infinity();
  return bias_ + weights_.dot(((f - mean_).array() / scale_.array()).matrix());
}

void RejectionVerifier::save(StateWriter& out) const {
  const auto vector = [](const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  out.put(static_cast<int32_t>(weights_.size()));
  out.put(vector(mean_));
  out.put(vector(scale_));
  out.put(vector(weights_));
  out.put(bias_);
  out.put(threshold_);
}

RejectionVerifier RejectionVerifier::load(StateReader& in) {
  const auto features = in.get<int32_t>();
  const auto mean = in.get_vector<double>(), scale = in.get_vector<double>(),
             weights = in.get_vector<double>();
  RejectionVerifier v;
  v.bias_ = in.get<double>();
  v.threshold_ = in.get<double>();
  if (features == 0 && mean.empty() && scale.empty() && weights.empty()) return RejectionVerifier{};
  // Six features, and since file version 15 one term per word after them.
  const auto n = static_cast<size_t>(features);
  if (features < kFeatures || features > kFeatures + kMostWords || mean.size() != n ||
      scale.size() != n || weights.size() != n)
    throw std::runtime_error("an implausible rejection verifier in a speech model");
  v.words_ = features - kFeatures;
  v.mean_ = Eigen::Map<const Eigen::VectorXd>(mean.data(), features);
  v.scale_ = Eigen::Map<const Eigen::VectorXd>(scale.data(), features);
  v.weights_ = Eigen::Map<const Eigen::VectorXd>(weights.data(), features);
  if (!v.mean_.allFinite() || !v.weights_.allFinite() || !(v.scale_.array() > 0).all() ||
      !v.scale_.allFinite() || !std::isfinite(v.bias_) || std::isnan(v.threshold_))
    throw std::runtime_error("a rejection verifier with values that are not numbers");
  return v;
}

}  // namespace cubsim::speech
