#include "speech/text_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace cubsim::speech {

void write_text_atomically(const std::filesystem::path& path, const std::string& text,
                           const std::string& what) {
  const std::filesystem::path temporary =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(getpid()));
  {
    std::ofstream out(temporary);
    out << text;
    if (!out) throw std::runtime_error(path.string() + ": cannot write the " + what);
  }
  std::error_code failed;
  std::filesystem::rename(temporary, path, failed);
  if (failed) {
    std::filesystem::remove(temporary, failed);
    throw std::runtime_error(path.string() + ": cannot write the " + what);
  }
}

}  // namespace cubsim::speech
