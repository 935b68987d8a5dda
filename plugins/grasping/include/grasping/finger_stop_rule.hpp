// When the closing or opening fingers count as stopped. Window 0: every finger motor is slower
// than stopped_speed at this instant. Window w > 0: every finger motor's net motion over the last
// w seconds is below stopped_speed x w, so a finger jittering on a held object (fast, but back
// and forth) counts as stopped while a finger still closing, however slowly, does not.
#ifndef GRASPING_FINGER_STOP_RULE_HPP
#define GRASPING_FINGER_STOP_RULE_HPP

#include <deque>
#include <vector>

namespace grasping {

class FingerStopRule {
 public:
  // Throws std::invalid_argument naming the parameter when stopped_speed is not > 0 or the
  // window is negative or not finite.
  FingerStopRule(double stopped_speed, double window);

  // A new motion begins: the positions seen before it say nothing about it.
  void restart();
  // One observation per tick; true when the fingers count as stopped at `now`. With a window,
  // false until the observations since restart() span it.
  bool stopped(double now, const std::vector<double>& positions_deg, double max_speed_deg);

 private:
  struct Sample {
    double time;
    std::vector<double> positions_deg;
  };

  bool net_motion_small(const std::vector<double>& positions_deg) const;

  double stopped_speed_, window_;
  std::deque<Sample> history_;
};

}  // namespace grasping

#endif  // GRASPING_FINGER_STOP_RULE_HPP
