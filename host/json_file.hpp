// Writing JSON results so that a crash never leaves a half-written file behind.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace cubsim::host {

// Writes to FILE.tmp-<pid> beside the target, flushes, then renames over the target.
void write_json_atomically(const std::filesystem::path& file, const nlohmann::json& value);

}  // namespace cubsim::host
