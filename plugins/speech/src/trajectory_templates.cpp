#include "speech/trajectory_templates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cubsim::speech {
namespace {

double rms_distance(const nn::Sequence& a, const nn::Sequence& b) {
  return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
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
    double margin) {
  if (!(quantile > 0 && quantile <= 1) || !(margin > 0))
    throw std::invalid_argument("trajectory templates need a quantile in (0, 1] and a margin > 0");
  TrajectoryTemplates templates;
  for (size_t w = 0; w < by_word_group.size(); ++w) {
    std::vector<double> distances;
    for (const auto& trajectories : by_word_group[w]) {
      if (trajectories.empty()) continue;
      nn::Sequence mean = nn::Sequence::Zero(trajectories[0].rows(), trajectories[0].cols());
      for (const auto& t : trajectories) mean += t;
      mean /= static_cast<double>(trajectories.size());
      for (const auto& t : trajectories) distances.push_back(rms_distance(t, mean));
      templates.means_.push_back(std::move(mean));
      templates.word_of_.push_back(w);
    }
    if (distances.empty())
      throw std::invalid_argument("a trajectory template needs at least one utterance");
    std::sort(distances.begin(), distances.end());
    const auto at = static_cast<size_t>(quantile * static_cast<double>(distances.size() - 1));
    templates.reach_.push_back(distances[at] * margin + 1e-9);
  }
  return templates;
}

double TrajectoryTemplates::relative_distance(const nn::Sequence& trajectory, size_t word) const {
  if (empty()) return 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t m = 0; m < means_.size(); ++m)
    if (word_of_[m] == word && trajectory.rows() == means_[m].rows() &&
        trajectory.cols() == means_[m].cols())
      nearest = std::min(nearest, rms_distance(trajectory, means_[m]));
  return nearest / reach_.at(word);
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
  for (const double reach : templates.reach_)
    if (!(reach > 0)) throw std::runtime_error("a trajectory template of the wrong reach");
  return templates;
}

}  // namespace cubsim::speech
