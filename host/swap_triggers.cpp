#include "swap_triggers.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <sstream>

#include "simulation.hpp"

namespace cubsim::host {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
constexpr auto kLookInterval = std::chrono::milliseconds(100);
constexpr auto kSettleTime = std::chrono::milliseconds(300);
}  // namespace

bool stdin_is_terminal() {
  return ::isatty(STDIN_FILENO) == 1;
}

ScheduledSwaps::ScheduledSwaps(std::vector<ScheduledSwap> swaps) : pending_(std::move(swaps)) {
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const auto& a, const auto& b) { return a.sim_time < b.sim_time; });
}

void ScheduledSwaps::poll(Simulation& simulation) {
  // Half a step of slack: a swap at t is due at the boundary nearest to t.
  const double now = simulation.context().sim_time + 0.5 * simulation.step();
  while (next_ < pending_.size() && pending_[next_].sim_time <= now) {
    const ScheduledSwap& swap = pending_[next_++];
    simulation.swap(swap.instance, swap.file);
  }
}

LibraryWatcher::Stamp LibraryWatcher::stamp_of(const fs::path& file) {
  std::error_code error;
  Stamp stamp;
  stamp.time = fs::last_write_time(file, error);
  if (error) return {};
  stamp.size = fs::file_size(file, error);
  return error ? Stamp{} : stamp;
}

LibraryWatcher::LibraryWatcher(const Simulation& simulation) {
  for (const auto& instance : simulation.instances()) {
    if (instance->is_physics()) continue;
    const fs::path& file = instance->library().file;
    const Stamp now = stamp_of(file);
    watched_[instance->spec().instance] = Watched{file, now, now, Clock::now()};
    spdlog::info("watching {} for instance '{}'", file.string(), instance->spec().instance);
  }
}

void LibraryWatcher::poll(Simulation& simulation) {
  const auto now = Clock::now();
  if (now < next_look_) return;
  next_look_ = now + kLookInterval;
  for (auto& [instance, watched] : watched_) {
    const Stamp current = stamp_of(watched.file);
    if (current == Stamp{}) continue;  // being replaced: look again later
    if (!(current == watched.seen)) {
      watched.seen = current;
      watched.seen_at = now;
      continue;
    }
    if (current == watched.loaded || now - watched.seen_at < kSettleTime) continue;
    // Whether it was taken or refused, this file version has had its chance.
    watched.loaded = current;
    spdlog::info("{} changed: swapping '{}'", watched.file.string(), instance);
    simulation.swap(instance, watched.file);
  }
}

void TerminalCommands::poll(Simulation& simulation) {
  pollfd input{STDIN_FILENO, POLLIN, 0};
  if (::poll(&input, 1, 0) <= 0 || !(input.revents & POLLIN)) return;
  std::array<char, 1024> buffer;
  const ssize_t n = ::read(STDIN_FILENO, buffer.data(), buffer.size());
  if (n <= 0) return;
  pending_.append(buffer.data(), static_cast<size_t>(n));
  for (size_t end; (end = pending_.find('\n')) != std::string::npos;) {
    const std::string line = pending_.substr(0, end);
    pending_.erase(0, end + 1);
    execute(line, simulation);
  }
}

void TerminalCommands::execute(const std::string& line, Simulation& simulation) {
  std::istringstream words(line);
  std::string command, instance, file;
  words >> command >> instance >> file;
  if (command.empty()) return;
  if (command == "reload" && !instance.empty()) {
    fs::path library = file;
    if (library.empty()) {
      for (const auto& i : simulation.instances())
        if (i->spec().instance == instance) library = i->library().file;
    }
    if (library.empty()) {
      std::cerr << "no plugin instance is named '" << instance << "'\n";
      return;
    }
    simulation.swap(instance, library);
    return;
  }
  std::cerr << "commands: reload <instance> [library file]  (swap in the rebuilt library)\n";
}

SwapTriggers::SwapTriggers(const Simulation& simulation, std::vector<ScheduledSwap> scheduled,
                           bool watch)
    : scheduled_(std::move(scheduled)), terminal_(stdin_is_terminal()) {
  if (watch) watcher_.emplace(simulation);
}

void SwapTriggers::poll(Simulation& simulation) {
  scheduled_.poll(simulation);
  if (watcher_) watcher_->poll(simulation);
  if (terminal_) commands_.poll(simulation);
}

}  // namespace cubsim::host
