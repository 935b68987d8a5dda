// Errors in user input (world files, URDF, part maps): always "file:line: what is wrong. what to do".
#pragma once

#include <stdexcept>
#include <string>

namespace cubsim::host {

struct SourceLocation {
  std::string file;
  int line = 0;
  std::string str() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
};

class LoadError : public std::runtime_error {
 public:
  LoadError(const SourceLocation& where, const std::string& message)
      : std::runtime_error(where.str() + ": " + message), where_(where) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

}  // namespace cubsim::host
