#include "run_progress.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>

namespace cubsim::host {

RunProgress::RunProgress(double step, uint64_t budget)
    : step_(step),
      budget_(budget),
      enabled_(::isatty(STDERR_FILENO) == 1 && spdlog::get_level() <= spdlog::level::info),
      begin_(std::chrono::steady_clock::now()),
      last_draw_(begin_) {}

RunProgress::~RunProgress() {
  if (drawn_) std::fputs("\r\033[K", stderr);  // leave the terminal line clean for the summary
}

void RunProgress::update(uint64_t ticks_done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(500)) return;
  last_draw_ = now;
  const double wall = std::chrono::duration<double>(now - begin_).count();
  const double sim = static_cast<double>(ticks_done) * step_;
  const double total = static_cast<double>(budget_) * step_;
  std::fprintf(stderr, "\r\033[K  t = %.2f / %.2f s  (%3.0f%%, real-time factor %.1f)", sim, total,
               budget_ ? 100.0 * static_cast<double>(ticks_done) / static_cast<double>(budget_) : 0.0,
               wall > 0 ? sim / wall : 0.0);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace cubsim::host
