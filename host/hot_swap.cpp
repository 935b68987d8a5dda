#include "hot_swap.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include "simulation.hpp"

namespace cubsim::host {

namespace fs = std::filesystem;

namespace {

// A name no earlier swap of this process used, so that the loader maps the new file afresh.
fs::path unique_copy_name(const fs::path& file) {
  static std::atomic<uint64_t> counter{0};
  return fs::temp_directory_path() / ("cubsim-swap-" + std::to_string(::getpid()) + "-" +
                                      std::to_string(++counter) + "-" + file.filename().string());
}

// Maps a private copy of `file`; the copy is deleted once mapped (the mapping outlives the name).
LoadAttempt load_fresh_copy(const fs::path& file) {
  LoadAttempt attempt;
  const fs::path copy = unique_copy_name(file);
  std::error_code error;
  fs::copy_file(file, copy, fs::copy_options::overwrite_existing, error);
  if (error) {
    attempt.refusal = file.string() + " cannot be copied for loading: " + error.message();
    return attempt;
  }
  attempt = load_plugin_library(file, copy);
  fs::remove(copy, error);
  return attempt;
}

std::string compatibility_refusal(const PluginInstance& running, const PluginLibrary& library) {
  if (library.name() != running.library().name())
    return library.file.string() + " is plugin '" + library.name() + "', but instance '" +
           running.spec().instance + "' runs plugin '" + running.library().name() + "'";
  if (library.descriptor->kind != running.descriptor().kind)
    return library.file.string() + " is a " + kind_name(library.descriptor->kind) +
           " plugin, but instance '" + running.spec().instance + "' is a " +
           kind_name(running.descriptor().kind) + " plugin";
  return {};
}

// Stops a replacement that will not take over; its own errors no longer matter.
void discard(std::unique_ptr<PluginInstance>& replacement) {
  try {
    replacement->stop();
  } catch (const std::exception& e) {
    spdlog::debug("discarded replacement: {}", e.what());
  }
  replacement.reset();
}

}  // namespace

PreparedSwap prepare_swap(PluginInstance& running, const fs::path& file) {
  PreparedSwap swap;
  const std::string who = "instance '" + running.spec().instance + "'";
  if (running.is_physics()) {
    swap.refusal = who + " is the physics backend, which holds the scene; it cannot be swapped";
    return swap;
  }
  std::vector<uint8_t> state;
  try {
    state = running.save_state();
  } catch (const std::exception& e) {
    swap.refusal = e.what();
    return swap;
  }
  LoadAttempt attempt = load_fresh_copy(file);
  if (!attempt.library) {
    swap.refusal = attempt.refusal;
    return swap;
  }
  if (std::string refusal = compatibility_refusal(running, *attempt.library); !refusal.empty()) {
    swap.refusal = refusal;
    return swap;
  }
  const std::string new_version = attempt.library->version();
  swap.replacement = std::make_unique<PluginInstance>(running.spec(), std::move(*attempt.library),
                                                      running.context());
  try {
    swap.replacement->configure();
    swap.replacement->start();
    swap.replacement->load_state(state);
  } catch (const std::exception& e) {
    swap.refusal = e.what();
    discard(swap.replacement);
    return swap;
  }
  // Draws made while configuring and starting came from a scratch stream; from here on the new
  // instance continues the old one's stream exactly.
  swap.replacement->continue_from(running);
  swap.record = SwapRecord{running.context().sim_time,
                           running.spec().instance,
                           running.library().name(),
                           running.library().version(),
                           new_version,
                           state.size(),
                           file,
                           {}};
  return swap;
}

ResidentMemory resident_memory() {
  ResidentMemory memory;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    std::istringstream fields(line);
    std::string key;
    int64_t kib = -1;
    if (!(fields >> key >> kib)) continue;
    if (key == "VmRSS:") memory.total_kib = kib;
    if (key == "RssAnon:") memory.anonymous_kib = kib;
    if (key == "RssFile:") memory.file_kib = kib;
  }
  return memory;
}

nlohmann::json to_json(const ResidentMemory& memory) {
  return {{"total_kib", memory.total_kib},
          {"anonymous_kib", memory.anonymous_kib},
          {"file_kib", memory.file_kib}};
}

nlohmann::json to_json(const SwapRecord& record) {
  return {{"sim_time_s", record.sim_time},     {"instance", record.instance},
          {"plugin", record.plugin},           {"old_version", record.old_version},
          {"new_version", record.new_version}, {"state_bytes", record.state_bytes},
          {"file", record.file.string()},      {"resident", to_json(record.memory)}};
}

nlohmann::json to_json(const SwapRefusal& refusal) {
  return {{"sim_time_s", refusal.sim_time},
          {"instance", refusal.instance},
          {"file", refusal.file.string()},
          {"reason", refusal.reason}};
}

// Runs at a tick boundary (from the tick hook or between ticks), never inside a plugin step.
std::string Simulation::swap(const std::string& instance, const fs::path& file) {
  auto it = std::find_if(instances_.begin(), instances_.end(),
                         [&](const auto& i) { return i->spec().instance == instance; });
  std::string refusal;
  if (it == instances_.end()) {
    refusal = "no plugin instance is named '" + instance + "'";
  } else {
    PreparedSwap prepared = prepare_swap(**it, file);
    if (prepared.replacement) {
      // The retired instance is destroyed here and its library released: the loader may unmap
      // it (it keeps it when, say, live thread-local destructors still point into it). Nothing
      // the host keeps points into a retired library, so correctness never depends on either.
      *it = std::move(prepared.replacement);
      prepared.record.memory = resident_memory();
      spdlog::info("swapped '{}' ({} {} -> {}), {} bytes of state moved at t = {} s", instance,
                   prepared.record.plugin, prepared.record.old_version, prepared.record.new_version,
                   prepared.record.state_bytes, prepared.record.sim_time);
      swaps_.push_back(std::move(prepared.record));
      return {};
    }
    refusal = prepared.refusal;
  }
  spdlog::error("swap of '{}' refused, the old instance keeps running: {}", instance, refusal);
  swap_refusals_.push_back(SwapRefusal{context_.sim_time, instance, file, refusal});
  return refusal;
}

}  // namespace cubsim::host
