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

std::vector<int> ModellingFields::models() const {
  // Single-linkage groups, as simulations.cpp counts models: a field joins the group of any
  // field closer than the tolerance (RMS over the active features).
  const double d = static_cast<double>(active_.size());
  std::vector<int> group(static_cast<size_t>(fields_.rows()));
  for (size_t k = 0; k < group.size(); ++k) group[k] = static_cast<int>(k);
  auto root = [&](int k) {
    while (group[k] != k) k = group[k] = group[group[k]];
    return k;
  };
  for (Eigen::Index a = 0; a < fields_.rows(); ++a)
    for (Eigen::Index b = a + 1; b < fields_.rows(); ++b) {
      double sum = 0;
      for (int e : active_) sum += std::pow(fields_(a, e) - fields_(b, e), 2);
      if (std::sqrt(sum / d) < reseeding_.duplicate_tolerance)
        group[root(static_cast<int>(a))] = root(static_cast<int>(b));
    }
  for (size_t k = 0; k < group.size(); ++k) group[k] = root(static_cast<int>(k));
  return group;
}

int ModellingFields::reseed() {
  if (active_.empty()) return 0;
  const Eigen::Index fields = fields_.rows();
  const Eigen::Index objects = objects_.rows();
  const double d = static_cast<double>(active_.size());
  auto distance = [&](Eigen::Index k, Eigen::Index i) {  // RMS, as models are told apart
    double sum = 0;
    for (int e : active_) sum += std::pow(fields_(k, e) - objects_(i, e), 2);
    return std::sqrt(sum / d);
  };
  const Eigen::VectorXd variance = active_variances();
  auto scaled = [&](Eigen::Index k, Eigen::Index i) {  // in units of the fuzziness
    double sum = 0;
    for (size_t c = 0; c < active_.size(); ++c)
      sum += std::pow(fields_(k, active_[c]) - objects_(i, active_[c]), 2) / variance[c];
    return std::sqrt(sum);
  };

  const Eigen::MatrixXd f = associations();
  const Eigen::VectorXd weight = f.rowwise().sum();
  const std::vector<int> model = models();

  // A model should have one field per object it holds (its mass, the sum of f over its fields,
  // rounded), and at least one.
  std::vector<double> mass(static_cast<size_t>(fields), 0.0);
  for (Eigen::Index k = 0; k < fields; ++k) mass[model[k]] += weight[k];
  std::vector<long> wanted(static_cast<size_t>(fields), 0);
  for (Eigen::Index k = 0; k < fields; ++k)
    if (model[k] == k) wanted[k] = std::max(1L, std::lround(mass[k]));

  // The objects a model holds: those whose association summed over its fields exceeds 1/2.
  // While the fuzziness is large only a model of most fields holds any (and the reach test
  // below keeps its fields together).
  std::vector<int> holder(static_cast<size_t>(objects), -1);
  for (Eigen::Index i = 0; i < objects; ++i) {
    std::vector<double> held(static_cast<size_t>(fields), 0.0);
    for (Eigen::Index k = 0; k < fields; ++k) held[model[k]] += f(k, i);
    const auto best = std::max_element(held.begin(), held.end());
    if (*best > 0.5) holder[i] = static_cast<int>(best - held.begin());
  }

  // The heaviest field of each model stays where it is. The model's other fields, up to the
  // number it wants, are its spares; the rest, and the fields that hold nothing, are surplus.
  std::vector<Eigen::Index> by_weight(static_cast<size_t>(fields));
  for (Eigen::Index k = 0; k < fields; ++k) by_weight[k] = k;
  std::stable_sort(by_weight.begin(), by_weight.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return weight[a] > weight[b]; });
  std::vector<long> placed(static_cast<size_t>(fields), 0);
  std::vector<Eigen::Index> spares, surplus;
  Eigen::VectorXd worst = Eigen::VectorXd::Constant(objects, INFINITY);
  Eigen::VectorXd worst_scaled = worst;
  auto explain = [&](Eigen::Index k) {
    for (Eigen::Index i = 0; i < objects; ++i) {
      worst[i] = std::min(worst[i], distance(k, i));
      worst_scaled[i] = std::min(worst_scaled[i], scaled(k, i));
    }
  };
  for (Eigen::Index k : by_weight) {
    const int g = model[k];
    if (weight[k] < reseeding_.idle_weight || placed[g] >= wanted[g]) {
      surplus.push_back(k);
    } else if (placed[g]++ == 0) {
      explain(k);
    } else {
      spares.push_back(k);
    }
  }

  int moved = 0;
  // Places field k on the object of model g explained worst; `only_if_poor`: only when no field
  // represents that object yet: it is farther than the model tolerance from every placed field,
  // and out of its reach (more than `reach` fuzziness units), which it is not while the fields
  // are still fuzzy and have not committed to objects.
  auto place = [&](Eigen::Index k, int g, bool only_if_poor) {
    Eigen::Index object = -1;
    for (Eigen::Index i = 0; i < objects; ++i)
      if (holder[i] == g && (object < 0 || worst[i] > worst[object])) object = i;
    const bool move =
        object >= 0 && (!only_if_poor || (worst[object] >= reseeding_.duplicate_tolerance &&
                                          worst_scaled[object] > reseeding_.reach));
    if (move) {
      for (int e : active_) fields_(k, e) = objects_(object, e);
      ++moved;
    }
    explain(k);
    return move;
  };
  // Spares separate a model's fields onto its distinct objects; they stay when those objects
  // are all represented already (two identical objects share one model).
  for (Eigen::Index k : spares) place(k, model[k], true);
  // Surplus fields, lightest first, go to the models with fewer fields than objects, and
  // otherwise onto the object explained worst if it is out of reach of every field.
  for (auto it = surplus.rbegin(); it != surplus.rend(); ++it) {
    int needy = -1;
    for (Eigen::Index g = 0; g < fields; ++g)
      if (placed[g] < wanted[g] &&
          (needy < 0 || wanted[g] - placed[g] > wanted[needy] - placed[needy]))
        needy = static_cast<int>(g);
    if (needy >= 0 && place(*it, needy, false)) {
      ++placed[needy];
      continue;
    }
    Eigen::Index object = 0;
    if (worst_scaled.maxCoeff(&object) <= reseeding_.threshold) continue;
    for (int e : active_) fields_(*it, e) = objects_(object, e);
    explain(*it);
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
