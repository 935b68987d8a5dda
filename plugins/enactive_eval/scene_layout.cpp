#include "scene_layout.hpp"

#include <algorithm>
#include <cmath>

namespace enactive_eval {

std::vector<Spot> random_layout(size_t count, const Region& region, double min_distance,
                                const std::vector<Spot>& keep_clear, double clear_distance,
                                const std::function<double()>& uniform01,
                                const std::optional<Region>& first_region, double first_clearance) {
  constexpr int kAttempts = 200;
  const auto far_from = [](const Spot& s, const std::vector<Spot>& others, double d) {
    for (const Spot& o : others)
      if (std::hypot(s.x - o.x, s.y - o.y) < d) return false;
    return true;
  };
  // Whole layouts are redrawn, so that an unlucky first spot cannot block the rest.
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    std::vector<Spot> spots;
    for (int tries = 0; spots.size() < count && tries < kAttempts; ++tries) {
      const Region& r = spots.empty() && first_region ? *first_region : region;
      const Spot s{r.x_min + (r.x_max - r.x_min) * uniform01(),
                   r.y_min + (r.y_max - r.y_min) * uniform01()};
      const bool clear_of_first =
          spots.empty() || far_from(s, {spots.front()}, std::max(min_distance, first_clearance));
      if (far_from(s, spots, min_distance) && far_from(s, keep_clear, clear_distance) &&
          clear_of_first)
        spots.push_back(s);
    }
    if (spots.size() == count) return spots;
  }
  throw std::runtime_error("cannot place " + std::to_string(count) + " objects " +
                           std::to_string(min_distance) +
                           " m apart in the region; widen 'region' or lower 'min_distance'");
}

}  // namespace enactive_eval
