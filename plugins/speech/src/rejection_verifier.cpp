#include "speech/rejection_verifier.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cubsim::speech {
namespace {

double log_of(double x) {
  return std::log(std::max(x, 1e-12));
}

Eigen::MatrixXd stacked(const std::vector<RecognitionEvidence>& accept,
                        const std::vector<RecognitionEvidence>& reject, Eigen::VectorXd& target) {
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> labels;
  for (const auto* set : {&accept, &reject})
    for (const RecognitionEvidence& e : *set)
      if (Eigen::VectorXd f = e.features(); f.size()) {
        rows.push_back(std::move(f));
        labels.push_back(set == &accept ? 1.0 : 0.0);
      }
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), RejectionVerifier::kFeatures);
  for (size_t r = 0; r < rows.size(); ++r) x.row(static_cast<Eigen::Index>(r)) = rows[r];
  target =
      Eigen::Map<const Eigen::VectorXd>(labels.data(), static_cast<Eigen::Index>(labels.size()));
  return x;
}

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

RejectionVerifier RejectionVerifier::fit(const std::vector<RecognitionEvidence>& accept,
                                         const std::vector<RecognitionEvidence>& reject,
                                         double ridge) {
  if (!(ridge > 0 && ridge < 1e6))
    throw std::invalid_argument("a rejection verifier's ridge must be above 0");
  Eigen::VectorXd y;
  const Eigen::MatrixXd x = stacked(accept, reject, y);
  if (y.size() == 0 || y.sum() == 0 || y.sum() == static_cast<double>(y.size()))
    throw std::invalid_argument(
        "a rejection verifier needs known words heard right and unknown words to tell apart");
  RejectionVerifier v;
  v.mean_ = x.colwise().mean().transpose();
  v.scale_ = ((x.rowwise() - v.mean_.transpose()).array().square().colwise().mean().sqrt() + 1e-9)
                 .matrix()
                 .transpose();
  Eigen::MatrixXd z(x.rows(), kFeatures + 1);
  z.leftCols(kFeatures) =
      ((x.rowwise() - v.mean_.transpose()).array().rowwise() / v.scale_.transpose().array())
          .matrix();
  z.col(kFeatures).setOnes();
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(kFeatures + 1);
  Eigen::VectorXd penalty = Eigen::VectorXd::Constant(kFeatures + 1, ridge);
  penalty(kFeatures) = 1e-9;  // the bias is not shrunk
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
  v.weights_ = beta.head(kFeatures);
  v.bias_ = beta(kFeatures);
  return v;
}

double RejectionVerifier::log_odds(const RecognitionEvidence& evidence) const {
  const Eigen::VectorXd f = evidence.features();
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
  const auto n = static_cast<size_t>(kFeatures);
  if (features != kFeatures || mean.size() != n || scale.size() != n || weights.size() != n)
    throw std::runtime_error("an implausible rejection verifier in a speech model");
  v.mean_ = Eigen::Map<const Eigen::VectorXd>(mean.data(), kFeatures);
  v.scale_ = Eigen::Map<const Eigen::VectorXd>(scale.data(), kFeatures);
  v.weights_ = Eigen::Map<const Eigen::VectorXd>(weights.data(), kFeatures);
  if (!v.mean_.allFinite() || !v.weights_.allFinite() || !(v.scale_.array() > 0).all() ||
      !v.scale_.allFinite() || !std::isfinite(v.bias_) || std::isnan(v.threshold_))
    throw std::runtime_error("a rejection verifier with values that are not numbers");
  return v;
}

}  // namespace cubsim::speech
