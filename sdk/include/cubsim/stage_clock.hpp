// CPU time of a plugin's stages, for its own report. Header only: no part of the plugin ABI.
#pragma once

#include <ctime>
#include <map>
#include <string>

namespace cubsim {

// The calling thread's CPU time in ms: on a machine shared with other jobs, wall time would
// count their work too.
inline double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// Adds the thread CPU time since the previous lap (or since construction) to a stage's total.
class StageClock {
 public:
  explicit StageClock(std::map<std::string, double>& totals) : totals_(totals) {}
  void lap(const std::string& stage) {
    const double now = thread_cpu_ms();
    totals_[stage] += now - last_;
    last_ = now;
  }

 private:
  std::map<std::string, double>& totals_;
  double last_ = thread_cpu_ms();
};

}  // namespace cubsim
