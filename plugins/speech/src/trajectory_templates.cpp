#include "speech/trajectory_templates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace cubsim::speech {

namespace {

// A trajectory's values step by step (row-major), as the alignment reads them.
struct FlatTrajectory {
  const double* values;
  Eigen::Index steps, dims;
  double at(Eigen::Index step, Eigen::Index dim) const { return values[step * dims + dim]; }
};

std::vector<double> row_major(const nn::Sequence& t) {
  std::vector<double> values(static_cast<size_t>(t.size()));
  for (Eigen::Index i = 0; i < t.rows(); ++i)
    for (Eigen::Index d = 0; d < t.cols(); ++d)
      values[static_cast<size_t>(i * t.cols() + d)] = t(i, d);
  return values;
}

// The squared distance of a's step i to b's step j, summed over the values in the order of
// Eigen's squaredNorm, so the cost is the same to the last bit as before the flat layout; at
// most `step_limit` (infinity: uncapped).
double step_cost(const FlatTrajectory& a, Eigen::Index i, const FlatTrajectory& b, Eigen::Index j,
                 double step_limit) {
  double step = 0;
  for (Eigen::Index d = 0; d < a.dims; ++d) {
    const double difference = a.at(i, d) - b.at(j, d);
    step += difference * difference;
  }
  return std::min(step, step_limit);
}

// The most a step of `dims` values costs under TemplateMetric::step_cap.
double step_limit_of(double step_cap, Eigen::Index dims) {
  return step_cap > 0 ? step_cap * step_cap * static_cast<double>(dims)
                      : std::numeric_limits<double>::infinity();
}

// The cheapest alignment's summed squared step (trajectory_distance before its root mean), or
// infinity once every alignment of a's first steps costs more than `abandon_above`: costs only
// grow along a path, so such a pair can no longer be among the nearest.
double alignment_cost(const FlatTrajectory& a, const FlatTrajectory& b, int band,
                      double abandon_above, double step_limit) {
  const Eigen::Index n = a.steps, m = b.steps;
  const double inf = std::numeric_limits<double>::infinity();
  // Two rows of cost(i, j), the cheapest alignment of a's first i steps with b's first j; on
  // the stack for the usual lengths (recognition runs thousands of alignments per utterance).
  constexpr Eigen::Index kStackSteps = 64;
  std::array<double, 2 * (kStackSteps + 1)> on_stack;
  std::vector<double> on_heap;
  double* previous = on_stack.data();
  if (m > kStackSteps) on_heap.resize(static_cast<size_t>(2 * (m + 1))), previous = on_heap.data();
  double* current = previous + (m + 1);
  std::fill(previous, previous + 2 * (m + 1), inf);
  previous[0] = 0;
  for (Eigen::Index i = 1; i <= n; ++i) {
    const Eigen::Index first = std::max<Eigen::Index>(1, i - band);
    const Eigen::Index last = std::min(m, i + band);
    // Only the band's cells and the one before it are read in the next row.
    for (Eigen::Index j = std::max<Eigen::Index>(0, first - 1); j <= std::min(m, last + 1); ++j)
      current[j] = inf;
    double row_cheapest = inf;
    for (Eigen::Index j = first; j <= last; ++j) {
      const double cost = step_cost(a, i - 1, b, j - 1, step_limit) +
                          std::min({previous[j - 1], previous[j], current[j - 1]});
      current[j] = cost;
      row_cheapest = std::min(row_cheapest, cost);
    }
    if (row_cheapest > abandon_above) return inf;
    std::swap(previous, current);
  }
  return previous[m];
}

double alignment_cost(const nn::Sequence& a, const nn::Sequence& b, int band, double abandon_above,
                      double step_limit) {
  const std::vector<double> flat_a = row_major(a), flat_b = row_major(b);
  return alignment_cost({flat_a.data(), a.rows(), a.cols()}, {flat_b.data(), b.rows(), b.cols()},
                        band, abandon_above, step_limit);
}

bool alignable(const nn::Sequence& a, const nn::Sequence& b, int band) {
  return a.cols() == b.cols() && a.rows() > 0 && std::abs(a.rows() - b.rows()) <= band;
}

// The cost of aligning step i with step i throughout, summed as alignment_cost sums a path, so
// never below it; infinity for trajectories of other shapes.
double diagonal_cost(const FlatTrajectory& a, const FlatTrajectory& b, double step_limit) {
  if (a.steps != b.steps || a.dims != b.dims) return std::numeric_limits<double>::infinity();
  double cost = 0;
  for (Eigen::Index i = 0; i < a.steps; ++i) cost = step_cost(a, i, b, i, step_limit) + cost;
  return cost;
}

// The root mean of an alignment cost over the trajectory's values.
double distance_of_cost(double cost, const nn::Sequence& a) {
  return std::sqrt(cost / static_cast<double>(a.size()));
}

}  // namespace

namespace {
// One table for reading and writing the names, so that the two cannot drift apart.
constexpr std::pair<TemplateFeatures, const char*> kTemplateFeatureNames[] = {
    {TemplateFeatures::SomTrajectory, "trajectory"},
    {TemplateFeatures::BandPatterns, "patterns"},
    {TemplateFeatures::Cepstra, "cepstra"}};
}  // namespace

TemplateFeatures parse_template_features(const std::string& name) {
  for (const auto& [features, known] : kTemplateFeatureNames)
    if (name == known) return features;
  throw std::invalid_argument("template features '" + name +
                              "': use trajectory (the SOM trajectory), patterns (the band "
                              "patterns the SOM is fed) or cepstra (their cepstra and loudness)");
}

const char* template_features_name(TemplateFeatures features) {
  for (const auto& [known, name] : kTemplateFeatureNames)
    if (features == known) return name;
  return "trajectory";
}

double trajectory_distance(const nn::Sequence& a, const nn::Sequence& b, int band,
                           double step_cap) {
  if (!alignable(a, b, band)) return std::numeric_limits<double>::infinity();
  if (band == 0 && !(step_cap > 0))
    return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
  return distance_of_cost(alignment_cost(a, b, band, std::numeric_limits<double>::infinity(),
                                         step_limit_of(step_cap, a.cols())),
                          a);
}

namespace {

// The mean of the `neighbours` smallest distances (all of them when there are fewer).
double nearest_mean(std::vector<double> distances, int neighbours) {
  if (distances.empty()) return std::numeric_limits<double>::infinity();
  const auto k = std::min(distances.size(), static_cast<size_t>(std::max(neighbours, 1)));
  std::partial_sort(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k),
                    distances.end());
  double sum = 0;
  for (size_t i = 0; i < k; ++i) sum += distances[i];
  return sum / static_cast<double>(k);
}

nn::Sequence mean_of(const std::vector<nn::Sequence>& trajectories) {
  nn::Sequence mean = nn::Sequence::Zero(trajectories[0].rows(), trajectories[0].cols());
  for (const auto& t : trajectories) mean += t;
  return mean / static_cast<double>(trajectories.size());
}

}  // namespace

TrajectoryTemplates TrajectoryTemplates::fit(const std::vector<std::vector<nn::Sequence>>& by_word,
                                             double quantile, double margin) {
  std::vector<std::vector<std::vector<nn::Sequence>>> one_group;
  for (const auto& trajectories : by_word) one_group.push_back({trajectories});
  return fit_groups(one_group, quantile, margin);
}

TrajectoryTemplates TrajectoryTemplates::fit_groups(
    const std::vector<std::vector<std::vector<nn::Sequence>>>& by_word_group, double quantile,
    double margin, TemplateMetric metric) {
  if (!(quantile > 0 && quantile <= 1) || !(margin > 0))
    throw std::invalid_argument("trajectory templates need a quantile in (0, 1] and a margin > 0");
  if (metric.band < 0 || metric.band > 19 || metric.neighbours < 1 || metric.neighbours > 1000)
    throw std::invalid_argument(
        "trajectory templates need a band from 0 to 19 steps and 1 to 1000 neighbours");
  if (!(metric.step_cap >= 0) || !std::isfinite(metric.step_cap))
    throw std::invalid_argument("trajectory templates need a step cap of 0 (none) or above");
  TrajectoryTemplates templates;
  templates.metric_ = metric;
  for (size_t w = 0; w < by_word_group.size(); ++w) {
    std::vector<nn::Sequence> means;
    std::vector<size_t> group_of;
    for (size_t g = 0; g < by_word_group[w].size(); ++g)
      if (!by_word_group[w][g].empty())
        means.push_back(mean_of(by_word_group[w][g])), group_of.push_back(g);
    if (means.empty())
      throw std::invalid_argument("a trajectory template needs at least one utterance");
    std::vector<double> distances;
    for (size_t m = 0; m < means.size(); ++m)
      for (const auto& t : by_word_group[w][group_of[m]]) {
        std::vector<double> to_means;
        for (size_t other = 0; other < means.size(); ++other)
          if (other != m || means.size() == 1)
            to_means.push_back(trajectory_distance(t, means[other], metric.band, metric.step_cap));
        distances.push_back(nearest_mean(std::move(to_means), metric.neighbours));
      }
    std::sort(distances.begin(), distances.end());
    const auto at = static_cast<size_t>(quantile * static_cast<double>(distances.size() - 1));
    templates.reach_.push_back(distances[at] * margin + 1e-9);
    for (auto& mean : means) {
      templates.means_.push_back(std::move(mean));
      templates.word_of_.push_back(w);
    }
  }
  if (metric.shared_reach) {
    const double mean = std::accumulate(templates.reach_.begin(), templates.reach_.end(), 0.0) /
                        static_cast<double>(templates.reach_.size());
    std::fill(templates.reach_.begin(), templates.reach_.end(), mean);
  }
  templates.round_to_stored_precision();
  templates.index_means_by_word();
  return templates;
}

double TrajectoryTemplates::relative_distance(const nn::Sequence& trajectory, size_t word) const {
  if (empty()) return 0.0;
  const auto& means = means_of_word_.at(word);
  std::vector<double> distances;
  distances.reserve(means.size());
  if (metric_.band == 0) {
    for (const size_t m : means)
      distances.push_back(trajectory_distance(trajectory, means_[m], 0, metric_.step_cap));
    return nearest_mean(std::move(distances), metric_.neighbours) / reach_.at(word);
  }
  // A mean whose alignment already costs more than the k-th cheapest known cannot be among
  // the k nearest: its search is abandoned, and its distance (infinity) is left out by
  // nearest_mean, which sums the same nearest distances as before. The diagonal path's cost
  // bounds each alignment from above (summed in the same order, so also in floating point);
  // the means are searched cheapest diagonal first, so the bound tightens early.
  const auto k = static_cast<size_t>(std::max(metric_.neighbours, 1));
  std::vector<std::pair<double, size_t>> by_diagonal;
  by_diagonal.reserve(means.size());
  const std::vector<double> heard_values = row_major(trajectory);
  const FlatTrajectory heard{heard_values.data(), trajectory.rows(), trajectory.cols()};
  const auto flat_mean = [&](size_t m) {
    return FlatTrajectory{flat_means_[m].data(), means_[m].rows(), means_[m].cols()};
  };
  const double step_limit = step_limit_of(metric_.step_cap, trajectory.cols());
  for (const size_t m : means)
    by_diagonal.push_back({diagonal_cost(heard, flat_mean(m), step_limit), m});
  std::sort(by_diagonal.begin(), by_diagonal.end());
  const double diagonal_bound =
      by_diagonal.size() >= k ? by_diagonal[k - 1].first : std::numeric_limits<double>::infinity();
  std::vector<double> nearest_costs;  // a max-heap of the k smallest alignment costs so far
  for (const auto& [diagonal, m] : by_diagonal) {
    if (!alignable(trajectory, means_[m], metric_.band)) {
      distances.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    const double bound =
        nearest_costs.size() < k ? diagonal_bound : std::min(diagonal_bound, nearest_costs.front());
    const double cost = alignment_cost(heard, flat_mean(m), metric_.band, bound, step_limit);
    distances.push_back(distance_of_cost(cost, trajectory));
    if (std::isinf(cost)) continue;
    nearest_costs.push_back(cost);
    std::push_heap(nearest_costs.begin(), nearest_costs.end());
    if (nearest_costs.size() > k) {
      std::pop_heap(nearest_costs.begin(), nearest_costs.end());
      nearest_costs.pop_back();
    }
  }
  return nearest_mean(std::move(distances), metric_.neighbours) / reach_.at(word);
}

void TrajectoryTemplates::set_fillers(const std::vector<nn::Sequence>& fillers) {
  if (empty()) throw std::invalid_argument("fillers need the words' templates first");
  if (has_fillers_) {  // drop the old ones, which are last
    const size_t filler_word = reach_.size() - 1;
    while (!word_of_.empty() && word_of_.back() == filler_word)
      word_of_.pop_back(), means_.pop_back();
    reach_.pop_back();
    has_fillers_ = false;
  }
  if (fillers.empty()) {
    index_means_by_word();
    return;
  }
  const double mean_reach =
      std::accumulate(reach_.begin(), reach_.end(), 0.0) / static_cast<double>(reach_.size());
  const size_t filler_word = reach_.size();
  for (const nn::Sequence& filler : fillers) {
    if (filler.cols() != means_.front().cols())
      throw std::invalid_argument("a filler template of another width than the words'");
    means_.push_back(filler);
    word_of_.push_back(filler_word);
  }
  reach_.push_back(mean_reach);
  has_fillers_ = true;
  round_to_stored_precision();
  index_means_by_word();
}

double TrajectoryTemplates::filler_distance(const nn::Sequence& trajectory) const {
  if (!has_fillers_) return std::numeric_limits<double>::infinity();
  return relative_distance(trajectory, reach_.size() - 1);
}

void TrajectoryTemplates::round_to_stored_precision() {
  for (nn::Sequence& mean : means_) mean = mean.cast<float>().cast<double>();
}

void TrajectoryTemplates::index_means_by_word() {
  means_of_word_.assign(reach_.size(), {});
  flat_means_.clear();
  for (size_t m = 0; m < means_.size(); ++m) {
    means_of_word_.at(word_of_[m]).push_back(m);
    flat_means_.push_back(row_major(means_[m]));
  }
}

void TrajectoryTemplates::scale_reach(double factor) {
  for (double& r : reach_) r *= factor;
}

void TrajectoryTemplates::save(StateWriter& out) const {
  out.put(static_cast<uint64_t>(reach_.size()));
  out.put(reach_);
  out.put(static_cast<uint64_t>(means_.size()));
  for (size_t m = 0; m < means_.size(); ++m) {
    out.put(static_cast<uint64_t>(word_of_[m]));
    out.put(static_cast<int32_t>(means_[m].rows()));
    out.put(static_cast<int32_t>(means_[m].cols()));
    // 32-bit floats since file version 11: the fillers multiply the templates.
    out.put(std::vector<float>(means_[m].data(), means_[m].data() + means_[m].size()));
  }
  out.put(static_cast<int32_t>(metric_.band));
  out.put(static_cast<int32_t>(metric_.neighbours));
  out.put(static_cast<int32_t>(metric_.features));
  out.put(static_cast<int32_t>(has_fillers_));
  out.put(metric_.step_cap);
}

namespace {

nn::Sequence read_mean(StateReader& in) {
  const auto rows = in.get<int32_t>(), cols = in.get<int32_t>();
  std::vector<double> values;
  if (in.version() >= 11) {
    const std::vector<float> stored = in.get_vector<float>();
    values.assign(stored.begin(), stored.end());
  } else {
    values = in.get_vector<double>();
  }
  if (rows < 1 || cols < 1 || values.size() != static_cast<size_t>(rows) * cols)
    throw std::runtime_error("a trajectory template of the wrong shape");
  return Eigen::Map<const nn::Sequence>(values.data(), rows, cols);
}

}  // namespace

TrajectoryTemplates TrajectoryTemplates::load(StateReader& in) {
  TrajectoryTemplates templates;
  const auto words = in.get<uint64_t>();
  if (words > 100000) throw std::runtime_error("implausible number of trajectory templates");
  if (in.version() < 5) {  // one mean per word, each followed by its reach
    for (uint64_t w = 0; w < words; ++w) {
      templates.means_.push_back(read_mean(in));
      templates.word_of_.push_back(w);
      templates.reach_.push_back(in.get<double>());
    }
  } else {
    templates.reach_ = in.get_vector<double>();
    const auto means = in.get<uint64_t>();
    if (templates.reach_.size() != words || means > 10000000)
      throw std::runtime_error("implausible trajectory templates");
    for (uint64_t m = 0; m < means; ++m) {
      const auto word = in.get<uint64_t>();
      if (word >= words) throw std::runtime_error("a trajectory template names no word");
      templates.word_of_.push_back(word);
      templates.means_.push_back(read_mean(in));
    }
  }
  if (in.version() >= 6) {
    templates.metric_.band = in.get<int32_t>();
    templates.metric_.neighbours = in.get<int32_t>();
    if (templates.metric_.band < 0 || templates.metric_.band > 19 ||
        templates.metric_.neighbours < 1 || templates.metric_.neighbours > 1000)
      throw std::runtime_error("implausible trajectory template metric");
  }
  if (in.version() >= 9) {
    const auto features = in.get<int32_t>();
    if (features < 0 || features > 2)
      throw std::runtime_error("unknown template features in a speech model");
    templates.metric_.features = static_cast<TemplateFeatures>(features);
  }
  if (in.version() >= 11) {
    const auto fillers = in.get<int32_t>();
    if (fillers != 0 && fillers != 1)
      throw std::runtime_error("an implausible filler flag in a speech model");
    templates.has_fillers_ = fillers == 1 && templates.reach_.size() >= 2;
  }
  if (in.version() >= 16) {
    templates.metric_.step_cap = in.get<double>();
    if (!(templates.metric_.step_cap >= 0) || !std::isfinite(templates.metric_.step_cap))
      throw std::runtime_error("an implausible template step cap in a speech model");
  }
  for (const double reach : templates.reach_)
    if (!(reach > 0)) throw std::runtime_error("a trajectory template of the wrong reach");
  templates.index_means_by_word();
  return templates;
}

}  // namespace cubsim::speech
