#include "plugin_finder.hpp"

#include <boost/dll/runtime_symbol_info.hpp>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>

namespace cubsim::host {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> environment_folders() {
  std::vector<fs::path> out;
  const char* raw = std::getenv("CUBSIM_PLUGIN_PATH");
  if (raw == nullptr) return out;
  std::stringstream list(raw);
  std::string item;
  while (std::getline(list, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

std::vector<fs::path> executable_folders() {
  const fs::path bin = boost::dll::program_location().parent_path().string();
  return {bin.parent_path() / "plugins", bin.parent_path() / CUBSIM_PLUGIN_INSTALL_SUBDIR};
}

std::vector<fs::path> shared_objects_in(const fs::path& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file(ec) && entry.path().extension() == ".so") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

PluginFinder::PluginFinder(const std::vector<fs::path>& extra_folders) {
  std::vector<fs::path> all = extra_folders;
  for (auto& f : environment_folders()) all.push_back(f);
  for (auto& f : executable_folders()) all.push_back(f);
  std::set<fs::path> seen;
  for (auto& folder : all) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(folder, ec);
    if (ec) canonical = folder;
    if (seen.insert(canonical).second) folders_.push_back(canonical);
  }
}

PluginLibrary PluginFinder::load_file(const fs::path& file) {
  if (!fs::exists(file)) throw std::runtime_error("plugin library " + file.string() + " does not exist");
  LoadAttempt attempt = load_plugin_library(file);
  if (!attempt.library) throw std::runtime_error(attempt.refusal);
  return std::move(*attempt.library);
}

PluginLibrary PluginFinder::find(const std::string& name) const {
  std::vector<std::string> refusals;
  for (const fs::path& folder : folders_) {
    for (const fs::path& candidate : {folder / (name + ".so"), folder / ("lib" + name + ".so")}) {
      std::error_code ec;
      if (!fs::exists(candidate, ec)) continue;
      LoadAttempt attempt = load_plugin_library(candidate);
      if (!attempt.library) {
        refusals.push_back(attempt.refusal);
        continue;
      }
      if (attempt.library->name() != name) {
        refusals.push_back(candidate.string() + " holds plugin '" + attempt.library->name() +
                           "', not '" + name + "'");
        continue;
      }
      return std::move(*attempt.library);
    }
  }
  std::ostringstream message;
  message << "plugin '" << name << "' not found. Searched:";
  for (const fs::path& folder : folders_) message << "\n  " << folder.string() << "/" << name << ".so";
  if (!refusals.empty()) {
    message << "\nRefused:";
    for (const auto& r : refusals) message << "\n  " << r;
  }
  message << "\nBuild the plugin, or add its folder with --plugin-path or CUBSIM_PLUGIN_PATH";
  throw std::runtime_error(message.str());
}

PluginFinder::Listing PluginFinder::list_all() const {
  Listing listing;
  std::set<std::string> names;
  for (const fs::path& folder : folders_) {
    for (const fs::path& file : shared_objects_in(folder)) {
      LoadAttempt attempt = load_plugin_library(file);
      if (!attempt.library) {
        listing.refused.push_back(attempt.refusal);
        continue;
      }
      if (names.insert(attempt.library->name()).second)
        listing.found.push_back(std::move(*attempt.library));
    }
  }
  return listing;
}

}  // namespace cubsim::host
