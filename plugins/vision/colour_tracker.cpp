#include "colour_tracker.hpp"

#include <cmath>
#include <limits>

namespace vision {

std::optional<size_t> ColourTracker::update(const std::vector<SeenObject>& objects) {
  std::optional<size_t> chosen;
  if (colour_ == kNone) return chosen;
  double best = -1;
  for (size_t i = 0; i < objects.size(); ++i) {
    const SeenObject& o = objects[i];
    if (colour_ >= 0 && o.found.colour != colour_) continue;
    // Near the last position wins while tracking; the largest wins when (re)acquiring.
    const double score =
        last_ ? -std::hypot(o.image.x - last_->x, o.image.y - last_->y) : o.found.area;
    if (!chosen || score > best) chosen = i, best = score;
  }
  if (chosen)
    last_ = objects[*chosen].image;
  else
    last_.reset();
  return chosen;
}

}  // namespace vision
