#include "speech/trajectory_templates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cubsim::speech {

double trajectory_distance(const nn::Sequence& a, const nn::Sequence& b, int band) {
  const Eigen::Index n = a.rows(), m = b.rows();
  if (a.cols() != b.cols() || n == 0 || std::abs(n - m) > band)
    return std::numeric_limits<double>::infinity();
  if (band == 0) return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
  // cost(i, j): the cheapest alignment of a's first i steps with b's first j.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(static_cast<size_t>((n + 1) * (m + 1)), inf);
  const auto at = [m](Eigen::Index i, Eigen::Index j) {
    return static_cast<size_t>(i * (m + 1) + j);
  };
  cost[0] = 0;
  for (Eigen::Index i = 1; i <= n; ++i)
    for (Eigen::Index j = std::max<Eigen::Index>(1, i - band); j <= std::min(m, i + band); ++j) {
      const double step = (a.row(i - 1) - b.row(j - 1)).squaredNorm();
      cost[at(i, j)] =
          step + std::min({cost[at(i - 1, j - 1)], cost[at(i - 1, j)], cost[at(i, j - 1)]});
    }
  return std::sqrt(cost[at(n, m)] / static_cast<double>(a.size()));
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
            to_means.push_back(trajectory_distance(t, means[other], metric.band));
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
  return templates;
}

double TrajectoryTemplates::relative_distance(const nn::Sequence& trajectory, size_t word) const {
  if (empty()) return 0.0;
  std::vector<double> distances;
  for (size_t m = 0; m < means_.size(); ++m)
    if (word_of_[m] == word)
      distances.push_back(trajectory_distance(trajectory, means_[m], metric_.band));
  return nearest_mean(std::move(distances), metric_.neighbours) / reach_.at(word);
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
    out.put(std::vector<double>(means_[m].data(), means_[m].data() + means_[m].size()));
  }
  out.put(static_cast<int32_t>(metric_.band));
  out.put(static_cast<int32_t>(metric_.neighbours));
}

namespace {

nn::Sequence read_mean(StateReader& in) {
  const auto rows = in.get<int32_t>(), cols = in.get<int32_t>();
  const std::vector<double> values = in.get_vector<double>();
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
  for (const double reach : templates.reach_)
    if (!(reach > 0)) throw std::runtime_error("a trajectory template of the wrong reach");
  return templates;
}

}  // namespace cubsim::speech
