#include "batch_progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace cubsim::host {

using Clock = std::chrono::steady_clock;

namespace {
constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(200);
}  // namespace

std::string clock_text(double seconds) {
  const auto total = static_cast<long>(std::lround(seconds));
  if (total >= 3600)
    return fmt::format("{}:{:02}:{:02}", total / 3600, total / 60 % 60, total % 60);
  return fmt::format("{}:{:02}", total / 60, total % 60);
}

BatchProgress::BatchProgress(size_t total)
    : total_(total), terminal_(::isatty(STDERR_FILENO) == 1), began_(Clock::now()) {}

void BatchProgress::update(size_t done, size_t failed, size_t running) {
  const bool changed = done != done_ || running != running_;
  done_ = done;
  failed_ = failed;
  running_ = running;
  if (!terminal_ || (!changed && Clock::now() < next_draw_)) return;
  draw();
}

void BatchProgress::draw() {
  next_draw_ = Clock::now() + kRedrawInterval;
  const double elapsed = std::chrono::duration<double>(Clock::now() - began_).count();
  const int filled = total_ ? static_cast<int>(kBarWidth * done_ / total_) : kBarWidth;
  const std::string left = done_ > 0 ? "~" + clock_text(elapsed / static_cast<double>(done_) *
                                                        static_cast<double>(total_ - done_))
                                     : "?";
  fmt::print(stderr, "\r[{}{}] {}/{}  failed {}  running {}  elapsed {}  left {}\033[K",
             std::string(static_cast<size_t>(filled), '#'),
             std::string(static_cast<size_t>(kBarWidth - filled), '.'), done_, total_, failed_,
             running_, clock_text(elapsed), left);
  std::fflush(stderr);
  drawn_ = true;
}

void BatchProgress::note(const std::string& line) {
  if (terminal_ && drawn_) fmt::print(stderr, "\r\033[K");
  fmt::print(stderr, "{}\n", line);
  if (terminal_ && drawn_) draw();
}

void BatchProgress::finish() {
  if (!terminal_) return;
  draw();
  fmt::print(stderr, "\n");
}

}  // namespace cubsim::host
