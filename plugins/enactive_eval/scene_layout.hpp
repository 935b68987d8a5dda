// Random layouts of the enactive scene: every object upright at a random place on the table,
// inside the arm's reach, no two closer than a minimum distance (and none on the basket).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

namespace enactive_eval {

struct Region {
  double x_min, x_max, y_min, y_max;  // world frame, m
};

struct Spot {
  double x, y;
};

// `uniform01` draws from the caller's random stream. `keep_clear` are places nothing may be put
// near (the basket). With `first_region`, the first spot is drawn there instead (the object a
// command names, inside the arm's reach), and the others keep `first_clearance` from it (room
// for the open hand coming down on it). Throws std::runtime_error when `count` spots do not
// fit after many tries.
std::vector<Spot> random_layout(size_t count, const Region& region, double min_distance,
                                const std::vector<Spot>& keep_clear, double clear_distance,
                                const std::function<double()>& uniform01,
                                const std::optional<Region>& first_region = std::nullopt,
                                double first_clearance = 0);

}  // namespace enactive_eval
