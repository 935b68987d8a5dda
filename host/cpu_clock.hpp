// CPU clocks for the run's figures. On a shared machine wall time mostly measures the wait for
// a core; the CPU a plugin (its thread) or the whole run (the process) used is what a real-time
// factor "on one core" means.
#pragma once

#include <ctime>

namespace cubsim::host {

inline double cpu_seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

inline double thread_cpu_seconds() {
  return cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
}
inline double process_cpu_seconds() {
  return cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
}

}  // namespace cubsim::host
