// A one-line progress display for long runs: sim time done of the budget and the real-time
// factor, redrawn at most twice a second — only when stderr is a terminal and logging is not
// quieted, so that logs and batch runs stay clean.
#pragma once

#include <chrono>
#include <cstdint>

namespace cubsim::host {

class RunProgress {
 public:
  RunProgress(double step, uint64_t budget);
  ~RunProgress();
  void update(uint64_t ticks_done);

 private:
  double step_;
  uint64_t budget_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point begin_, last_draw_;
};

}  // namespace cubsim::host
