#include "nmft/simulations.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "nmft/teacher_robot.hpp"

namespace nmft {

namespace {

std::vector<int> identity_categories(Eigen::Index n) {
  std::vector<int> c(static_cast<size_t>(n));
  std::iota(c.begin(), c.end(), 0);
  return c;
}

SimulationSpec incremental_feature() {
  SimulationSpec s;
  s.number = 1;
  s.title = "Simulation 1: incremental addition of a feature (R, then G)";
  s.objects.resize(5, 2);
  s.objects << 0.1, 0.4, 0.2, 0.5, 0.3, 0.2, 0.5, 0.3, 0.5, 0.1;
  s.category = identity_categories(5);
  s.prototypes = s.objects;
  s.fields = 5;
  s.steps = 25000;
  s.stages = {{0, 0, 1, "red"}, {12500, 1, 1, "green"}};
  s.baseline_stages = {{0, 0, 1, "red"}};
  return s;
}

SimulationSpec robot_postures() {
  SimulationSpec s;
  s.number = 2;
  s.title = "Simulation 2: categorisation of the teacher's postures (42 features)";
  const auto postures = basic_postures();
  s.objects.resize(static_cast<Eigen::Index>(postures.size()), 42);
  for (size_t p = 0; p < postures.size(); ++p) s.objects.row(p) = posture_features(postures[p]);
  s.category = identity_categories(s.objects.rows());
  s.prototypes = s.objects;
  s.fields = 5;
  s.steps = 250000;
  s.stages = {{0, 0, 42, "posture"}};
  return s;
}

SimulationSpec noisy_prototypes(std::mt19937_64& rng) {
  SimulationSpec s;
  s.number = 3;
  s.title = "Simulation 3: 1,000 noisy objects from 10 prototypes";
  s.prototypes.resize(10, 2);
  s.prototypes << 0.1, 0.8, 0.2, 1.0, 0.3, 0.1, 0.4, 0.5, 0.5, 0.2, 0.6, 0.3, 0.7, 0.4, 0.8, 0.9,
      0.9, 0.6, 1.0, 0.7;
  std::normal_distribution<double> noise(0.0, 0.05);
  s.objects.resize(1000, 2);
  for (int i = 0; i < 1000; ++i) {
    const int p = i / 100;
    s.category.push_back(p);
    for (int e = 0; e < 2; ++e) s.objects(i, e) = s.prototypes(p, e) + noise(rng);
  }
  s.fields = 10;
  s.steps = 25000;
  s.stages = {{0, 0, 2, "features"}};
  return s;
}

// Simulations 4–6 share the 112 two-arm actions; 5 and 6 add each action's word.
SimulationSpec actions(int number, std::mt19937_64& rng) {
  SimulationSpec s;
  s.number = number;
  const auto all = two_arm_actions();
  const Eigen::Index n = static_cast<Eigen::Index>(all.size());
  const bool words = number != 4;
  s.objects.resize(n, words ? 7 : 6);
  if (words) s.lexicon.emplace(static_cast<int>(n), rng);
  for (Eigen::Index i = 0; i < n; ++i) {
    s.objects.row(i).head(6) = joint_features(all[i]).transpose();
    if (words) s.objects(i, 6) = s.lexicon->feature(static_cast<int>(i));
  }
  s.category = identity_categories(n);
  s.prototypes = s.objects;
  s.fields = static_cast<int>(n);
  if (words) s.word_feature = 6;
  if (number == 4) {
    s.title = "Simulation 4: 112 two-arm actions (6 joint angles)";
    s.steps = 25000;
    s.stages = {{0, 0, 6, "actions"}};
  } else if (number == 5) {
    s.title = "Simulation 5: actions, then their words from half-time";
    s.steps = 25000;
    s.stages = {{0, 0, 6, "actions"}, {12500, 6, 1, "word"}};
  } else {
    s.title = "Simulation 6: left arm, right arm from 1/3, word from 2/3";
    s.steps = 30000;
    s.stages = {{0, 0, 3, "left_arm"}, {10000, 3, 3, "right_arm"}, {20000, 6, 1, "word"}};
  }
  return s;
}

double rms_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                    const std::vector<int>& columns) {
  double sum = 0;
  for (int c : columns) sum += (a[c] - b[c]) * (a[c] - b[c]);
  return std::sqrt(sum / static_cast<double>(columns.size()));
}

}  // namespace

double default_flow_per_step(int number) {
  switch (number) {
    case 2:
      return 3e-4;  // 42 features sharpen the similarity: the fields may move faster
    case 3:
      return 3e-7;  // 100 objects per field
    default:
      return 2e-5;
  }
}

SimulationSpec make_simulation(int number, std::mt19937_64& rng) {
  switch (number) {
    case 1:
      return incremental_feature();
    case 2:
      return robot_postures();
    case 3:
      return noisy_prototypes(rng);
    case 4:
    case 5:
    case 6:
      return actions(number, rng);
  }
  throw std::out_of_range("there is no NMFT simulation " + std::to_string(number) +
                          "; set simulation to 1, 2, 3, 4, 5 or 6");
}

int nearest_row(const Eigen::MatrixXd& rows, const Eigen::VectorXd& point,
                const std::vector<int>& columns) {
  int best = 0;
  double best_distance = INFINITY;
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    double d = 0;
    for (int c : columns) d += (rows(r, c) - point[c]) * (rows(r, c) - point[c]);
    if (d < best_distance) best = static_cast<int>(r), best_distance = d;
  }
  return best;
}

int count_models(const Eigen::MatrixXd& fields, const std::vector<int>& columns, double tolerance) {
  // Single-linkage groups: a field joins the group of any field closer than the tolerance.
  std::vector<int> group(static_cast<size_t>(fields.rows()));
  std::iota(group.begin(), group.end(), 0);
  auto root = [&](int k) {
    while (group[k] != k) k = group[k] = group[group[k]];
    return k;
  };
  for (Eigen::Index a = 0; a < fields.rows(); ++a)
    for (Eigen::Index b = a + 1; b < fields.rows(); ++b)
      if (rms_distance(fields.row(a), fields.row(b), columns) < tolerance)
        group[root(static_cast<int>(a))] = root(static_cast<int>(b));
  int models = 0;
  for (Eigen::Index k = 0; k < fields.rows(); ++k) models += root(static_cast<int>(k)) == k;
  return models;
}

double matched_fraction(const SimulationSpec& spec, const Eigen::MatrixXd& fields,
                        const std::vector<int>& columns) {
  int matched = 0;
  for (Eigen::Index i = 0; i < spec.objects.rows(); ++i) {
    const int k = nearest_row(fields, spec.objects.row(i), columns);
    matched += nearest_row(spec.prototypes, fields.row(k), columns) == spec.category[i];
  }
  return static_cast<double>(matched) / static_cast<double>(spec.objects.rows());
}

double max_prototype_error(const SimulationSpec& spec, const Eigen::MatrixXd& fields,
                           const std::vector<int>& columns) {
  double worst = 0;
  for (Eigen::Index p = 0; p < spec.prototypes.rows(); ++p) {
    const int k = nearest_row(fields, spec.prototypes.row(p), columns);
    double d = 0;
    for (int c : columns) d += std::pow(fields(k, c) - spec.prototypes(p, c), 2);
    worst = std::max(worst, std::sqrt(d));
  }
  return worst;
}

double named_fraction(const SimulationSpec& spec, const Eigen::MatrixXd& fields) {
  if (!spec.lexicon || spec.word_feature < 0) return NAN;
  std::vector<int> posture;
  for (int c = 0; c < spec.objects.cols(); ++c)
    if (c != spec.word_feature) posture.push_back(c);
  int named = 0;
  for (Eigen::Index p = 0; p < spec.prototypes.rows(); ++p) {
    const int k = nearest_row(fields, spec.prototypes.row(p), posture);
    named += spec.lexicon->nearest(fields(k, spec.word_feature)) == static_cast<int>(p);
  }
  return static_cast<double>(named) / static_cast<double>(spec.prototypes.rows());
}

namespace {

// One run of the field dynamics with the given feature stages.
SimulationResult run_stages(const SimulationSpec& spec, const std::vector<FeatureStage>& stages,
                            std::mt19937_64& rng, const RunOptions& options) {
  ModellingFields nmf(spec.objects, spec.fields, rng, {}, options.flow_per_step);
  Reseeding reseeding = options.reseeding;
  reseeding.duplicate_tolerance = options.merge_tolerance;
  nmf.set_reseeding(reseeding);
  SimulationResult result;
  result.record_every = options.record_every;
  for (long t = 0; t < spec.steps; ++t) {
    for (const FeatureStage& stage : stages) {
      if (stage.step != t) continue;
      if (t > 0)
        result.metrics["models_before_" + stage.label] =
            count_models(nmf.fields(), nmf.active_features(), options.merge_tolerance);
      nmf.add_features(stage.first, stage.count);
    }
    if (t % options.record_every == 0) result.history.push_back(nmf.field_lengths());
    nmf.step();
  }
  result.history.push_back(nmf.field_lengths());
  result.fields = nmf.fields();
  result.object_lengths = nmf.object_lengths();

  const std::vector<int>& columns = nmf.active_features();
  auto& m = result.metrics;
  m["models_found"] = count_models(result.fields, columns, options.merge_tolerance);
  m["matched_fraction"] = matched_fraction(spec, result.fields, columns);
  m["max_prototype_error"] = max_prototype_error(spec, result.fields, columns);
  m["reseeds"] = static_cast<double>(nmf.reseeds());
  return result;
}

}  // namespace

SimulationResult run_simulation(const SimulationSpec& spec, std::mt19937_64& rng,
                                const RunOptions& options) {
  std::mt19937_64 baseline_rng = rng;  // the companion run starts from the same fields
  SimulationResult result = run_stages(spec, spec.stages, rng, options);
  auto& m = result.metrics;
  if (!spec.baseline_stages.empty()) {
    const SimulationResult baseline = run_stages(spec, spec.baseline_stages, baseline_rng, options);
    for (const auto& [key, value] : baseline.metrics) m["baseline_" + key] = value;
  }
  m["objects"] = static_cast<double>(spec.objects.rows());
  m["categories"] = static_cast<double>(spec.prototypes.rows());
  m["fields"] = spec.fields;
  m["steps"] = static_cast<double>(spec.steps);
  m["reseeding"] = options.reseeding.enabled ? 1.0 : 0.0;
  if (spec.lexicon) m["named_fraction"] = named_fraction(spec, result.fields);
  return result;
}

}  // namespace nmft
