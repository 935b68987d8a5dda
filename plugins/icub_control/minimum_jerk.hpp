// A minimum-jerk point-to-point trajectory: the smooth profile the iCub's control boards use
// for position moves (zero velocity and acceleration at both ends).
#pragma once

#include <algorithm>

namespace icub {

class MinimumJerk {
 public:
  MinimumJerk() = default;
  MinimumJerk(double from, double to, double start_time, double duration)
      : from_(from), to_(to), start_(start_time), duration_(std::max(duration, 0.0)) {}

  double position(double t) const { return from_ + (to_ - from_) * shape(phase(t)); }
  double velocity(double t) const {
    if (duration_ <= 0) return 0;
    const double s = phase(t);
    return (to_ - from_) * 30 * s * s * (1 - s) * (1 - s) / duration_;
  }
  bool finished(double t) const { return t >= start_ + duration_; }
  double target() const { return to_; }
  double from() const { return from_; }
  double start_time() const { return start_; }
  double duration() const { return duration_; }

  // The mean speed is |to - from| / duration; the peak is 1.875 times that.
  static constexpr double kPeakToMeanSpeed = 1.875;

 private:
  double phase(double t) const {
    if (duration_ <= 0) return 1;
    return std::clamp((t - start_) / duration_, 0.0, 1.0);
  }
  static double shape(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

  double from_ = 0, to_ = 0, start_ = 0, duration_ = 0;
};

}  // namespace icub
