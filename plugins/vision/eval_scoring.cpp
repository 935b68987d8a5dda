#include "eval_scoring.hpp"

#include <cubsim/cubsim.h>

#include <algorithm>
#include <limits>

namespace vision {

std::vector<SeenEntry> parse_objects(const std::vector<double>& values, int width, int height) {
  constexpr size_t kFields = 10;
  std::vector<SeenEntry> seen;
  if (values.empty()) return seen;
  const size_t count = static_cast<size_t>(std::max(0.0, values[0]));
  for (size_t i = 0; i < count && 1 + (i + 1) * kFields <= values.size(); ++i) {
    const double* f = &values[1 + i * kFields];
    SeenEntry s;
    s.left_pixel = {f[0] * width, f[1] * height};
    s.root = {f[3], f[4], f[5]};
    s.colour = static_cast<int>(f[6]);
    s.roundness = f[8];
    seen.push_back(s);
  }
  return seen;
}

void score_frame(const std::vector<TruthInView>& truth, const std::vector<SeenEntry>& seen,
                 const std::vector<std::string>& colour_names, const ScoreSettings& settings,
                 EvalTally& tally) {
  ++tally.scenes;
  if (seen.size() == truth.size()) ++tally.count_correct;
  // Greedy matching by image distance, closest pairs first.
  struct Pair {
    double distance;
    size_t t, s;
  };
  std::vector<Pair> pairs;
  for (size_t t = 0; t < truth.size(); ++t)
    for (size_t s = 0; s < seen.size(); ++s) {
      const double d = cv::norm(truth[t].left_pixel - seen[s].left_pixel);
      if (d <= settings.gate_px) pairs.push_back({d, t, s});
    }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<bool> truth_taken(truth.size()), seen_taken(seen.size());
  for (const Pair& p : pairs) {
    if (truth_taken[p.t] || seen_taken[p.s]) continue;
    truth_taken[p.t] = seen_taken[p.s] = true;
    const TruthInView& t = truth[p.t];
    const SeenEntry& s = seen[p.s];
    ++tally.matched;
    tally.position_errors.push_back(cv::norm(t.root - s.root));
    if (s.colour >= 0 && static_cast<size_t>(s.colour) < colour_names.size() &&
        colour_names[static_cast<size_t>(s.colour)] == t.colour)
      ++tally.colour_correct;
    if (t.shape == CUBSIM_SHAPE_SPHERE || t.shape == CUBSIM_SHAPE_BOX) {
      const bool sphere = t.shape == CUBSIM_SHAPE_SPHERE;
      ++tally.round_total;
      if ((s.roundness >= settings.round_threshold) == sphere) ++tally.round_correct;
      (sphere ? tally.sphere_roundness : tally.cube_roundness).push_back(s.roundness);
    } else {
      tally.can_roundness.push_back(s.roundness);
    }
  }
  tally.missed += std::count(truth_taken.begin(), truth_taken.end(), false);
  tally.spurious += std::count(seen_taken.begin(), seen_taken.end(), false);
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const size_t i = static_cast<size_t>(at);
  const double f = at - static_cast<double>(i);
  return i + 1 < values.size() ? values[i] * (1 - f) + values[i + 1] * f : values[i];
}

}  // namespace vision
