#include "commands.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>

namespace cubsim::host {

int list_plugins(const std::vector<std::filesystem::path>& plugin_path, bool json) {
  const PluginFinder finder(plugin_path);
  const PluginFinder::Listing listing = finder.list_all();
  if (json) {
    nlohmann::json out = {{"searched", nlohmann::json::array()},
                          {"plugins", nlohmann::json::array()},
                          {"refused", listing.refused}};
    for (const auto& folder : finder.folders()) out["searched"].push_back(folder.string());
    for (const auto& lib : listing.found)
      out["plugins"].push_back({{"name", lib.name()},
                                {"version", lib.version()},
                                {"kind", kind_name(lib.descriptor->kind)},
                                {"abi", lib.abi()},
                                {"file", lib.file.string()},
                                {"description", lib.descriptor->description
                                                    ? lib.descriptor->description
                                                    : ""}});
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << "Searched:\n";
  for (const auto& folder : finder.folders()) std::cout << "  " << folder.string() << '\n';
  std::cout << '\n'
            << std::left << std::setw(20) << "NAME" << std::setw(10) << "VERSION" << std::setw(12)
            << "KIND" << std::setw(6) << "ABI" << "FILE\n";
  for (const auto& lib : listing.found)
    std::cout << std::setw(20) << lib.name() << std::setw(10) << lib.version() << std::setw(12)
              << kind_name(lib.descriptor->kind) << std::setw(6) << lib.abi() << lib.file.string()
              << '\n';
  if (!listing.refused.empty()) {
    std::cout << "\nRefused:\n";
    for (const auto& r : listing.refused) std::cout << "  " << r << '\n';
  }
  return 0;
}

}  // namespace cubsim::host
