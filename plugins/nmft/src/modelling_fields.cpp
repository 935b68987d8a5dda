#include "nmft/modelling_fields.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nmft {

double FuzzinessSchedule::variance(long steps) const {
  return sigma_a * sigma_a * std::exp(-alpha * static_cast<double>(steps)) + sigma_b * sigma_b;
}

ModellingFields::ModellingFields(Eigen::MatrixXd objects, int fields, std::mt19937_64& rng,
                                 FuzzinessSchedule schedule, double flow_per_step)
    : objects_(std::move(objects)),
      schedule_(schedule),
      flow_per_step_(flow_per_step),
      added_at_(static_cast<size_t>(objects_.cols()), -1) {
  if (objects_.rows() < 1 || objects_.cols() < 1 || fields < 1)
    throw std::invalid_argument("NMFT needs at least one object, one feature and one field");
  if (!(flow_per_step > 0)) throw std::invalid_argument("NMFT flow per step must be positive");
  // Random fields within the range the objects span in each feature.
  const Eigen::RowVectorXd low = objects_.colwise().minCoeff();
  const Eigen::RowVectorXd span = objects_.colwise().maxCoeff() - low;
  fields_.resize(fields, objects_.cols());
  for (Eigen::Index k = 0; k < fields_.rows(); ++k)
    for (Eigen::Index e = 0; e < fields_.cols(); ++e)
      fields_(k, e) = low[e] + span[e] * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

void ModellingFields::add_feature(int feature) {
  if (feature < 0 || feature >= objects_.cols())
    throw std::out_of_range("NMFT has no feature " + std::to_string(feature));
  if (is_active(feature)) return;
  added_at_[feature] = steps_;
  active_.push_back(feature);
}

void ModellingFields::add_features(int first, int count) {
  for (int e = first; e < first + count; ++e) add_feature(e);
}

bool ModellingFields::is_active(int feature) const {
  return added_at_.at(feature) >= 0;
}

Eigen::MatrixXd ModellingFields::active_columns(const Eigen::MatrixXd& m) const {
  Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(active_.size()));
  for (size_t c = 0; c < active_.size(); ++c) out.col(c) = m.col(active_[c]);
  return out;
}

Eigen::VectorXd ModellingFields::active_variances() const {
  Eigen::VectorXd v(active_.size());
  for (size_t c = 0; c < active_.size(); ++c)
    v[c] = schedule_.variance(steps_ - added_at_[active_[c]]);
  return v;
}

Eigen::MatrixXd ModellingFields::associations() const {
  const Eigen::ArrayXd inv_sd = active_variances().array().rsqrt();
  const Eigen::MatrixXd s =
      (active_columns(fields_).array().rowwise() * inv_sd.transpose()).matrix();
  const Eigen::MatrixXd o =
      (active_columns(objects_).array().rowwise() * inv_sd.transpose()).matrix();
  // log l(i|k) up to terms equal for every k, which the normalisation over k cancels.
  Eigen::MatrixXd log_l = s * o.transpose();
  log_l.colwise() -= 0.5 * s.rowwise().squaredNorm();
  log_l.rowwise() -= 0.5 * o.rowwise().squaredNorm().transpose();
  const Eigen::RowVectorXd best = log_l.colwise().maxCoeff();
  Eigen::MatrixXd f = (log_l.rowwise() - best).array().exp().matrix();
  f.array().rowwise() /= f.colwise().sum().array();
  return f;
}

void ModellingFields::step() {
  if (!active_.empty()) {
    const Eigen::MatrixXd f = associations();
    const Eigen::VectorXd weight = f.rowwise().sum();  // F_k
    const Eigen::MatrixXd pulled = f * objects_;       // sum_i f(k|i) O_ie
    const Eigen::VectorXd variance = active_variances();
    for (size_t c = 0; c < active_.size(); ++c) {
      const int e = active_[c];
      for (Eigen::Index k = 0; k < fields_.rows(); ++k) {
        if (weight[k] <= 0) continue;  // no object sees this field at all: it cannot move
        const double mean = pulled(k, e) / weight[k];
        const double decay = std::exp(-flow_per_step_ * weight[k] / variance[c]);
        fields_(k, e) = mean + (fields_(k, e) - mean) * decay;
      }
    }
  }
  ++steps_;
}

void ModellingFields::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

Eigen::VectorXd row_lengths(const Eigen::MatrixXd& values, const std::vector<int>& columns) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(values.rows());
  if (columns.empty()) return out;
  for (int c : columns) out += values.col(c).cwiseAbs2();
  return (out / static_cast<double>(columns.size())).cwiseSqrt();
}

Eigen::VectorXd ModellingFields::field_lengths() const {
  return row_lengths(fields_, active_);
}
Eigen::VectorXd ModellingFields::object_lengths() const {
  return row_lengths(objects_, active_);
}

}  // namespace nmft
