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
  if (!(quantile > 0 && quantile <= 1) || !(margin > 0))
    throw std::invalid_argument("trajectory templates need a quantile in (0, 1] and a margin > 0");
  TrajectoryTemplates templates;
  for (const auto& trajectories : by_word) {
    if (trajectories.empty())
      throw std::invalid_argument("a trajectory template needs at least one utterance");
    nn::Sequence mean = nn::Sequence::Zero(trajectories[0].rows(), trajectories[0].cols());
    for (const auto& t : trajectories) mean += t;
    mean /= static_cast<double>(trajectories.size());
    std::vector<double> distances;
    for (const auto& t : trajectories) distances.push_back(rms_distance(t, mean));
    std::sort(distances.begin(), distances.end());
    const auto at = static_cast<size_t>(quantile * static_cast<double>(distances.size() - 1));
    templates.means_.push_back(std::move(mean));
    templates.reach_.push_back(distances[at] * margin + 1e-9);
  }
  return templates;
}

double TrajectoryTemplates::relative_distance(const nn::Sequence& trajectory, size_t word) const {
  if (empty()) return 0.0;
  const nn::Sequence& mean = means_.at(word);
  if (trajectory.rows() != mean.rows() || trajectory.cols() != mean.cols())
    return std::numeric_limits<double>::infinity();
  return rms_distance(trajectory, mean) / reach_[word];
}

void TrajectoryTemplates::scale_reach(double factor) {
  for (double& r : reach_) r *= factor;
}

void TrajectoryTemplates::save(StateWriter& out) const {
  out.put(static_cast<uint64_t>(means_.size()));
  for (size_t w = 0; w < means_.size(); ++w) {
    out.put(static_cast<int32_t>(means_[w].rows()));
    out.put(static_cast<int32_t>(means_[w].cols()));
    out.put(std::vector<double>(means_[w].data(), means_[w].data() + means_[w].size()));
    out.put(reach_[w]);
  }
}

TrajectoryTemplates TrajectoryTemplates::load(StateReader& in) {
  TrajectoryTemplates templates;
  const auto words = in.get<uint64_t>();
  if (words > 100000) throw std::runtime_error("implausible number of trajectory templates");
  for (uint64_t w = 0; w < words; ++w) {
    const auto rows = in.get<int32_t>(), cols = in.get<int32_t>();
    const std::vector<double> values = in.get_vector<double>();
    const double reach = in.get<double>();
    if (rows < 1 || cols < 1 || values.size() != static_cast<size_t>(rows) * cols || !(reach > 0))
      throw std::runtime_error("a trajectory template of the wrong shape or reach");
    templates.means_.push_back(Eigen::Map<const nn::Sequence>(values.data(), rows, cols));
    templates.reach_.push_back(reach);
  }
  return templates;
}

}  // namespace cubsim::speech
