#include "grasping/finger_stop_rule.hpp"

#include <cmath>
#include <stdexcept>

namespace grasping {

namespace {

// Tick times are sums of dt: a sample exactly one window old may read a hair younger.
constexpr double kTimeSlack = 1e-9;

}  // namespace

FingerStopRule::FingerStopRule(double stopped_speed, double window)
    : stopped_speed_(stopped_speed), window_(window) {
  if (!(stopped_speed > 0) || !std::isfinite(stopped_speed))
    throw std::invalid_argument("grasping: 'stopped_speed' must be a number > 0 (deg/s)");
  if (!(window >= 0) || !std::isfinite(window))
    throw std::invalid_argument(
        "grasping: 'stopped_window' must be a number >= 0 (s; 0 = the instantaneous speed rule)");
}

void FingerStopRule::restart() {
  history_.clear();
}

bool FingerStopRule::stopped(double now, const std::vector<double>& positions_deg,
                             double max_speed_deg) {
  if (window_ == 0) return max_speed_deg < stopped_speed_;
  history_.push_back({now, positions_deg});
  // Keep the youngest sample that is at least one window old, and everything after it.
  const double window_start = now - window_ + kTimeSlack;
  while (history_.size() > 1 && history_[1].time <= window_start) history_.pop_front();
  if (history_.front().time > window_start) return false;
  return net_motion_small(positions_deg);
}

bool FingerStopRule::net_motion_small(const std::vector<double>& positions_deg) const {
  const std::vector<double>& then = history_.front().positions_deg;
  if (then.size() != positions_deg.size()) return false;
  const double allowed = stopped_speed_ * window_;
  for (size_t m = 0; m < positions_deg.size(); ++m)
    if (!(std::abs(positions_deg[m] - then[m]) < allowed)) return false;
  return true;
}

}  // namespace grasping
