#include "speech/terminal_progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace cubsim::speech {

TerminalProgress::TerminalProgress(std::string task, long total)
    : task_(std::move(task)), total_(total > 0 ? total : 1), enabled_(isatty(STDERR_FILENO) == 1) {}

TerminalProgress::~TerminalProgress() {
  if (enabled_ && last_percent_ >= 0) std::fputc('\n', stderr);
}

void TerminalProgress::update(long done, const std::string& detail) {
  if (!enabled_) return;
  const int percent = static_cast<int>(100 * done / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  std::fprintf(stderr, "\r%s: %3d%% %s   ", task_.c_str(), percent, detail.c_str());
  std::fflush(stderr);
}

}  // namespace cubsim::speech
