// One loaded plugin library: the mapping, and its checked descriptor.
#pragma once

#include <cubsim/cubsim.h>

#include <boost/dll/shared_library.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace cubsim::host {

struct PluginLibrary {
  std::filesystem::path file;
  std::shared_ptr<boost::dll::shared_library> library;  // keeps the code mapped
  const cubsim_plugin_descriptor* descriptor = nullptr;

  std::string name() const { return descriptor->name; }
  std::string version() const { return descriptor->version; }
  std::string abi() const;
};

// The outcome of trying one file: a library, or the one-sentence reason it was refused.
struct LoadAttempt {
  std::optional<PluginLibrary> library;
  std::string refusal;
};

// Loads `file` and checks its entry point, ABI version and struct sizes. `load_as` lets hot swap
// map a copy under a unique name; it defaults to the file itself.
LoadAttempt load_plugin_library(const std::filesystem::path& file,
                                const std::filesystem::path& load_as = {});

std::string host_abi();  // "1.0"
const char* kind_name(int32_t kind);

}  // namespace cubsim::host
