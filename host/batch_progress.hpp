// The progress of a batch on the terminal: one bar redrawn in place with done / failed /
// running, elapsed time and an estimate of the time left. Off a terminal (a cluster log) only
// the notes are printed, one a line.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace cubsim::host {

class BatchProgress {
 public:
  explicit BatchProgress(size_t total);
  void update(size_t done, size_t failed, size_t running);
  // A line of its own above the bar (e.g. an episode that failed).
  void note(const std::string& line);
  void finish();

 private:
  void draw();

  size_t total_;
  size_t done_ = 0, failed_ = 0, running_ = 0;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point began_;
  std::chrono::steady_clock::time_point next_draw_;
};

// "1:05" or "1:02:03".
std::string clock_text(double seconds);

}  // namespace cubsim::host
