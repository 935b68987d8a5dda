#include "batch_results.hpp"

#include <spdlog/spdlog.h>

#include <sstream>
#include <stdexcept>

namespace cubsim::host {

namespace fs = std::filesystem;

namespace {

void cut_torn_tail(const fs::path& file, const std::string& text) {
  if (text.empty() || text.back() == '\n') return;
  const size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  spdlog::warn("{}: dropping a torn last line (the batch was stopped while writing it)",
               file.string());
  fs::resize_file(file, keep);
}

}  // namespace

std::vector<nlohmann::json> read_results(const fs::path& file) {
  std::vector<nlohmann::json> results;
  if (!fs::exists(file)) return results;
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  cut_torn_tail(file, text);
  std::istringstream lines(text);
  std::string line;
  size_t number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty() || lines.eof()) continue;  // eof: the torn tail, already cut
    try {
      nlohmann::json result = nlohmann::json::parse(line);
      if (!result.contains("episode")) throw std::runtime_error("it has no episode number");
      results.push_back(std::move(result));
    } catch (const std::exception& e) {
      spdlog::warn("{}:{}: not a result line ({}); its episode will run again", file.string(),
                   number, e.what());
    }
  }
  return results;
}

std::set<uint64_t> finished_episodes(const std::vector<nlohmann::json>& results) {
  std::set<uint64_t> episodes;
  for (const auto& result : results) episodes.insert(result["episode"].get<uint64_t>());
  return episodes;
}

ResultsAppender::ResultsAppender(const fs::path& file) : out_(file, std::ios::app) {
  if (!out_) throw std::runtime_error("cannot open " + file.string() + " for appending");
}

void ResultsAppender::append(const nlohmann::json& line) {
  out_ << line.dump() << '\n';
  out_.flush();
}

void write_results_atomically(const fs::path& file, const std::vector<nlohmann::json>& lines) {
  const fs::path temporary = fs::path(file.string() + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    for (const auto& line : lines) out << line.dump() << '\n';
    if (!out.flush()) throw std::runtime_error("cannot write " + temporary.string());
  }
  fs::rename(temporary, file);
}

}  // namespace cubsim::host
