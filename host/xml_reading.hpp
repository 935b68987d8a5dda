// Reading user-written XML (world files, URDF, part maps) with errors that name file:line.
#pragma once

#include <tinyxml2.h>

#include <Eigen/Core>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "load_error.hpp"

namespace cubsim::host {

// Splits "1 2.5 -3" into numbers. Returns an explanation instead when the text is not exactly a
// whitespace-separated list of finite numbers.
struct ParsedNumbers {
  std::vector<double> values;
  std::string problem;  // empty when the text parsed
};
ParsedNumbers parse_numbers(std::string_view text);

// An XML file held in memory. Every accessor throws LoadError("file:line: ...") when the
// attribute it reads is malformed, so callers only write the happy path.
class XmlFile {
 public:
  // `kind` names the format in messages ("URDF", "world file", "part map").
  XmlFile(const std::filesystem::path& path, std::string_view kind);
  XmlFile(const XmlFile&) = delete;
  XmlFile& operator=(const XmlFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const tinyxml2::XMLElement& root() const { return *document_.RootElement(); }
  // The root element, which must be called `name`.
  const tinyxml2::XMLElement& root_named(const char* name) const;

  SourceLocation where(const tinyxml2::XMLElement& element) const;
  [[noreturn]] void fail(const tinyxml2::XMLElement& element, const std::string& message) const;

  std::optional<std::string> text(const tinyxml2::XMLElement& e, const char* name) const;
  std::string required_text(const tinyxml2::XMLElement& e, const char* name,
                            const std::string& hint) const;
  std::optional<double> number(const tinyxml2::XMLElement& e, const char* name) const;
  double number_or(const tinyxml2::XMLElement& e, const char* name, double fallback) const;
  double required_number(const tinyxml2::XMLElement& e, const char* name) const;
  // Exactly `count` numbers.
  std::optional<std::vector<double>> numbers(const tinyxml2::XMLElement& e, const char* name,
                                             size_t count) const;
  // `min_count` to `max_count` numbers.
  std::optional<std::vector<double>> numbers(const tinyxml2::XMLElement& e, const char* name,
                                             size_t min_count, size_t max_count) const;
  Eigen::Vector3d vector3_or(const tinyxml2::XMLElement& e, const char* name,
                             const Eigen::Vector3d& fallback) const;
  bool boolean_or(const tinyxml2::XMLElement& e, const char* name, bool fallback) const;

  // Fails on any attribute not in `allowed`, listing the allowed ones.
  void allow_attributes(const tinyxml2::XMLElement& e,
                        std::initializer_list<std::string_view> allowed) const;
  void allow_attributes(const tinyxml2::XMLElement& e,
                        const std::vector<std::string_view>& allowed) const;
  [[noreturn]] void fail_unknown_element(const tinyxml2::XMLElement& e,
                                         const std::string& allowed) const;

 private:
  std::filesystem::path path_;
  tinyxml2::XMLDocument document_;
};

}  // namespace cubsim::host
