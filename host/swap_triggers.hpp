// What starts a hot swap during `cubsim run`: a swap scheduled at a sim time (tests and
// scripted experiments), a plugin library changing on disk (--watch), or a command typed on the
// terminal (`reload <instance> [file]`). All of them act at a tick boundary.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cubsim::host {

class Simulation;

struct ScheduledSwap {
  double sim_time = 0;
  std::string instance;
  std::filesystem::path file;
};

// Swaps due at or before the current sim time, in the order given.
class ScheduledSwaps {
 public:
  explicit ScheduledSwaps(std::vector<ScheduledSwap> swaps);
  void poll(Simulation& simulation);

 private:
  std::vector<ScheduledSwap> pending_;  // sorted by sim time
  size_t next_ = 0;
};

// Polls the modification time and size of every non-physics instance's library file, a few
// times a second of wall time, and swaps once a changed file has been still for a moment (so a
// half-written file is not loaded).
class LibraryWatcher {
 public:
  explicit LibraryWatcher(const Simulation& simulation);
  void poll(Simulation& simulation);

 private:
  struct Stamp {
    std::filesystem::file_time_type time{};
    uintmax_t size = 0;
    bool operator==(const Stamp&) const = default;
  };
  struct Watched {
    std::filesystem::path file;
    Stamp loaded;  // what the running library was loaded from
    Stamp seen;    // the latest look
    std::chrono::steady_clock::time_point seen_at;
  };
  static Stamp stamp_of(const std::filesystem::path& file);

  std::map<std::string, Watched> watched_;  // by instance
  std::chrono::steady_clock::time_point next_look_;
};

// Reads whole lines from standard input without blocking; only used when it is a terminal.
class TerminalCommands {
 public:
  void poll(Simulation& simulation);

 private:
  void execute(const std::string& line, Simulation& simulation);
  std::string pending_;
};

// Every trigger the run asked for, behind one tick-boundary hook.
class SwapTriggers {
 public:
  SwapTriggers(const Simulation& simulation, std::vector<ScheduledSwap> scheduled, bool watch);
  void poll(Simulation& simulation);

 private:
  ScheduledSwaps scheduled_;
  std::optional<LibraryWatcher> watcher_;
  bool terminal_;
  TerminalCommands commands_;
};

bool stdin_is_terminal();

}  // namespace cubsim::host
