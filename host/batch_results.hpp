// The results file of a batch: one JSON line per finished episode, appended and flushed as each
// episode ends, so that a killed batch loses at most the line being written.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

namespace cubsim::host {

// Every complete line of `file` (none when it does not exist). A torn last line, left by a
// batch killed while writing, is cut off the file so that appends start on a fresh line.
std::vector<nlohmann::json> read_results(const std::filesystem::path& file);

std::set<uint64_t> finished_episodes(const std::vector<nlohmann::json>& results);

class ResultsAppender {
 public:
  explicit ResultsAppender(const std::filesystem::path& file);
  void append(const nlohmann::json& line);

 private:
  std::ofstream out_;
};

// Writes lines to `file` through a temporary file and a rename.
void write_results_atomically(const std::filesystem::path& file,
                              const std::vector<nlohmann::json>& lines);

}  // namespace cubsim::host
