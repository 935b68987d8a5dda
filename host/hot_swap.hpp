// Hot swap: replace a running plugin instance by one from a rebuilt library without losing
// what it learned. The new library is mapped from a private copy under a unique name, so the
// loader never hands back the old mapping and the build may overwrite its output at once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "plugin_instance.hpp"

namespace cubsim::host {

// Resident memory of the host process in KiB (/proc/self/status), -1 where unknown. Mapped
// library code counts as file-backed; heap and relocated library data as anonymous.
struct ResidentMemory {
  int64_t total_kib = -1;      // VmRSS
  int64_t anonymous_kib = -1;  // RssAnon
  int64_t file_kib = -1;       // RssFile
};
ResidentMemory resident_memory();
nlohmann::json to_json(const ResidentMemory& memory);

struct SwapRecord {
  double sim_time = 0;
  std::string instance;
  std::string plugin;
  std::string old_version;
  std::string new_version;
  uint64_t state_bytes = 0;
  std::filesystem::path file;
  ResidentMemory memory;  // the host's right after the swap
};

struct SwapRefusal {
  double sim_time = 0;
  std::string instance;
  std::filesystem::path file;
  std::string reason;
};

// A replacement ready to take over, or the one-sentence reason there is none. On refusal the
// running instance is untouched and keeps running.
struct PreparedSwap {
  std::unique_ptr<PluginInstance> replacement;
  SwapRecord record;
  std::string refusal;
};

// Saves `running`'s state, loads `file` from a fresh copy, creates, configures and starts the new
// instance with the same spec, moves the state in, and hands it `running`'s random stream and
// counters. Physics backends are refused: the scene lives inside them.
PreparedSwap prepare_swap(PluginInstance& running, const std::filesystem::path& file);

nlohmann::json to_json(const SwapRecord& record);
nlohmann::json to_json(const SwapRefusal& refusal);

}  // namespace cubsim::host
