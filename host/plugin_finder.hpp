// Plugin discovery: where the host looks, and loud reports of what it found and refused.
#pragma once

#include "plugin_library.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cubsim::host {

class PluginFinder {
 public:
  // Search order: extra folders (the world file's folder, then --plugin-path), the folders of
  // CUBSIM_PLUGIN_PATH, then the folders beside the executable (build tree and install tree).
  explicit PluginFinder(const std::vector<std::filesystem::path>& extra_folders);

  const std::vector<std::filesystem::path>& folders() const { return folders_; }

  // The library of plugin `name`; throws std::runtime_error listing every folder searched and
  // every candidate refused, with why.
  PluginLibrary find(const std::string& name) const;
  // A library given by path; throws with the refusal.
  static PluginLibrary load_file(const std::filesystem::path& file);

  struct Listing {
    std::vector<PluginLibrary> found;
    std::vector<std::string> refused;
  };
  // Every plugin library in every folder (the first of each name wins, as in find).
  Listing list_all() const;

 private:
  std::vector<std::filesystem::path> folders_;
};

}  // namespace cubsim::host
