#include "nmft/modelling_fields.hpp"

#include <algorithm>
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
  if (reseeding_.enabled && reseeding_.every > 0 && steps_ % reseeding_.every == 0) reseed();
}

int ModellingFields::reseed() {
  if (active_.empty()) return 0;
  const Eigen::Index fields = fields_.rows();
  const Eigen::Index objects = objects_.rows();
  const double d = static_cast<double>(active_.size());
  const Eigen::VectorXd variance = active_variances();
  // Distance between a field and an object in units of the fuzziness (the exponent of their
  // similarity is minus half its square).
  auto scaled = [&](Eigen::Index k, Eigen::Index i) {
    double sum = 0;
    for (size_t c = 0; c < active_.size(); ++c) {
      const double diff = fields_(k, active_[c]) - objects_(i, active_[c]);
      sum += diff * diff / variance[c];
    }
    return std::sqrt(sum);
  };
  auto rms = [&](Eigen::Index a, Eigen::Index b) {
    double sum = 0;
    for (int e : active_) sum += std::pow(fields_(a, e) - fields_(b, e), 2);
    return std::sqrt(sum / d);
  };

  const Eigen::VectorXd weight = associations().rowwise().sum();
  // Surplus fields: idle ones, and all but the heaviest of each group of coinciding fields.
  std::vector<bool> surplus(static_cast<size_t>(fields), false);
  for (Eigen::Index k = 0; k < fields; ++k) surplus[k] = weight[k] < reseeding_.idle_weight;
  for (Eigen::Index a = 0; a < fields; ++a)
    for (Eigen::Index b = a + 1; b < fields; ++b) {
      if (surplus[a] || surplus[b] || rms(a, b) >= reseeding_.duplicate_tolerance) continue;
      surplus[weight[a] < weight[b] ? a : b] = true;
    }

  // How well each object is explained by the fields that stay.
  Eigen::VectorXd worst = Eigen::VectorXd::Constant(objects, INFINITY);
  for (Eigen::Index k = 0; k < fields; ++k)
    if (!surplus[k])
      for (Eigen::Index i = 0; i < objects; ++i) worst[i] = std::min(worst[i], scaled(k, i));

  int moved = 0;
  for (Eigen::Index k = 0; k < fields; ++k) {
    if (!surplus[k]) continue;
    Eigen::Index i = 0;
    if (worst.maxCoeff(&i) <= reseeding_.threshold) break;
    for (int e : active_) fields_(k, e) = objects_(i, e);
    for (Eigen::Index j = 0; j < objects; ++j) worst[j] = std::min(worst[j], scaled(k, j));
    ++moved;
  }
  reseeds_ += moved;
  return moved;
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
