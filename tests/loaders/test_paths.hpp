// Where the loader tests find their input files.
#pragma once

#include <filesystem>

namespace cubsim::host::test {

inline std::filesystem::path loaders_dir() {
  return CUBSIM_LOADERS_TEST_DIR;
}
inline std::filesystem::path data_file(const char* name) {
  return loaders_dir() / "data" / name;
}

}  // namespace cubsim::host::test
