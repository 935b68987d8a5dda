#include "xml_reading.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace cubsim::host {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string in_quotes(std::string_view text) {
  return "'" + std::string(text) + "'";
}

std::string count_phrase(size_t min_count, size_t max_count) {
  if (min_count == max_count) return std::to_string(min_count);
  return std::to_string(min_count) + " to " + std::to_string(max_count);
}

// TinyXML2's "Error=XML_ERROR_MISMATCHED_ELEMENT ... Line number=3: XMLElement name=link" as
// "mismatched element: XMLElement name=link".
std::string xml_problem(const tinyxml2::XMLDocument& document) {
  std::string name = document.ErrorName();
  if (name.rfind("XML_ERROR_", 0) == 0) name = name.substr(10);
  for (char& c : name) c = c == '_' ? ' ' : static_cast<char>(std::tolower(c));
  const std::string text = document.ErrorStr() ? document.ErrorStr() : "";
  const size_t line_field = text.find("Line number=");
  const size_t detail = line_field == std::string::npos ? line_field : text.find(": ", line_field);
  return detail == std::string::npos ? name : name + ": " + text.substr(detail + 2);
}

}  // namespace

ParsedNumbers parse_numbers(std::string_view text) {
  ParsedNumbers result;
  size_t i = 0;
  while (i < text.size()) {
    if (is_space(text[i])) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < text.size() && !is_space(text[end])) ++end;
    std::string_view token = text.substr(i, end - i);
    std::string_view digits = token.front() == '+' ? token.substr(1) : token;
    double value = 0;
    const auto [stop, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || stop != digits.data() + digits.size() || digits.empty()) {
      result.problem = in_quotes(token) + " is not a number";
      return result;
    }
    if (!std::isfinite(value)) {
      result.problem = in_quotes(token) + " is not a finite number";
      return result;
    }
    result.values.push_back(value);
    i = end;
  }
  return result;
}

XmlFile::XmlFile(const std::filesystem::path& path, std::string_view kind) : path_(path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw LoadError({path.string(), 0}, std::string(kind) + " not found (or not a regular file); " +
                                            "check the path and that the file exists");
  }
  const tinyxml2::XMLError status = document_.LoadFile(path.string().c_str());
  if (status == tinyxml2::XML_ERROR_EMPTY_DOCUMENT ||
      (status == tinyxml2::XML_SUCCESS && document_.RootElement() == nullptr)) {
    throw LoadError({path.string(), 1},
                    "the " + std::string(kind) + " holds no XML element; is this the right file?");
  }
  if (status != tinyxml2::XML_SUCCESS) {
    throw LoadError({path.string(), std::max(1, document_.ErrorLineNum())},
                    "not a well-formed XML " + std::string(kind) + " (" + xml_problem(document_) +
                        "); fix the XML syntax at or after this line");
  }
}

const tinyxml2::XMLElement& XmlFile::root_named(const char* name) const {
  const tinyxml2::XMLElement& element = root();
  if (std::string_view(element.Name()) != name) {
    fail(element, "the root element is <" + std::string(element.Name()) + ">, expected <" + name +
                      ">; is this the right file?");
  }
  return element;
}

SourceLocation XmlFile::where(const tinyxml2::XMLElement& element) const {
  return {path_.string(), element.GetLineNum()};
}

void XmlFile::fail(const tinyxml2::XMLElement& element, const std::string& message) const {
  throw LoadError(where(element), message);
}

std::optional<std::string> XmlFile::text(const tinyxml2::XMLElement& e, const char* name) const {
  const char* value = e.Attribute(name);
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

std::string XmlFile::required_text(const tinyxml2::XMLElement& e, const char* name,
                                   const std::string& hint) const {
  std::optional<std::string> value = text(e, name);
  if (!value || value->empty()) {
    fail(e, "<" + std::string(e.Name()) + "> needs a " + name + "=\"...\" attribute; " + hint);
  }
  return *value;
}

std::optional<std::vector<double>> XmlFile::numbers(const tinyxml2::XMLElement& e, const char* name,
                                                    size_t min_count, size_t max_count) const {
  std::optional<std::string> value = text(e, name);
  if (!value) return std::nullopt;
  const std::string expected = count_phrase(min_count, max_count);
  ParsedNumbers parsed = parse_numbers(*value);
  if (!parsed.problem.empty()) {
    fail(e, std::string(name) + "=" + in_quotes(*value) + ": " + parsed.problem + "; write " +
                (max_count == 1 ? std::string("a number")
                                : expected + " numbers separated by spaces"));
  }
  if (parsed.values.size() < min_count || parsed.values.size() > max_count) {
    fail(e, std::string(name) + "=" + in_quotes(*value) + " has " +
                std::to_string(parsed.values.size()) + " number(s), expected " + expected);
  }
  return parsed.values;
}

std::optional<std::vector<double>> XmlFile::numbers(const tinyxml2::XMLElement& e, const char* name,
                                                    size_t count) const {
  return numbers(e, name, count, count);
}

std::optional<double> XmlFile::number(const tinyxml2::XMLElement& e, const char* name) const {
  std::optional<std::vector<double>> values = numbers(e, name, 1);
  if (!values) return std::nullopt;
  return values->front();
}

double XmlFile::number_or(const tinyxml2::XMLElement& e, const char* name, double fallback) const {
  return number(e, name).value_or(fallback);
}

double XmlFile::required_number(const tinyxml2::XMLElement& e, const char* name) const {
  std::optional<double> value = number(e, name);
  if (!value) {
    fail(e, "<" + std::string(e.Name()) + "> needs a " + name + "=\"number\" attribute");
  }
  return *value;
}

Eigen::Vector3d XmlFile::vector3_or(const tinyxml2::XMLElement& e, const char* name,
                                    const Eigen::Vector3d& fallback) const {
  std::optional<std::vector<double>> values = numbers(e, name, 3);
  if (!values) return fallback;
  return {(*values)[0], (*values)[1], (*values)[2]};
}

bool XmlFile::boolean_or(const tinyxml2::XMLElement& e, const char* name, bool fallback) const {
  std::optional<std::string> value = text(e, name);
  if (!value) return fallback;
  if (*value == "true" || *value == "1") return true;
  if (*value == "false" || *value == "0") return false;
  fail(e, std::string(name) + "=" + in_quotes(*value) + " is not a boolean; write true or false");
}

void XmlFile::allow_attributes(const tinyxml2::XMLElement& e,
                               std::initializer_list<std::string_view> allowed) const {
  allow_attributes(e, std::vector<std::string_view>(allowed));
}

void XmlFile::allow_attributes(const tinyxml2::XMLElement& e,
                               const std::vector<std::string_view>& allowed) const {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    bool known = false;
    for (std::string_view name : allowed) known = known || name == a->Name();
    if (known) continue;
    std::string list;
    for (std::string_view name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
    fail(e, "unknown attribute " + std::string(a->Name()) + "= on <" + e.Name() +
                ">; allowed: " + list);
  }
}

void XmlFile::fail_unknown_element(const tinyxml2::XMLElement& e,
                                   const std::string& allowed) const {
  fail(e, "unknown element <" + std::string(e.Name()) + ">; allowed here: " + allowed);
}

}  // namespace cubsim::host
