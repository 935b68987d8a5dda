#include "reaching/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace reaching {

Progress::Progress(std::string task, long total)
    : task_(std::move(task)), total_(total > 0 ? total : 1), enabled_(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
  if (enabled_ && last_percent_ >= 0) std::fputc('\n', stderr);
}

void Progress::update(long done) {
  if (!enabled_) return;
  const int percent = static_cast<int>(100 * done / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  std::fprintf(stderr, "\r%s: %3d%% (%ld of %ld)   ", task_.c_str(), percent, done, total_);
  std::fflush(stderr);
}

}  // namespace reaching
