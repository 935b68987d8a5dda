// cubsim::Host — the host services table as a C++ object.
#ifndef CUBSIM_HOST_HPP
#define CUBSIM_HOST_HPP

#include <cubsim/cubsim.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace cubsim {

using Pose = std::array<double, CUBSIM_POSE_SIZE>;

namespace detail {

inline bool parse_value(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}
inline bool parse_value(const std::string& text, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  out = static_cast<int>(v);
  return end != text.c_str() && *end == '\0';
}
inline bool parse_value(const std::string& text, long long& out) {
  char* end = nullptr;
  out = std::strtoll(text.c_str(), &end, 10);
  return end != text.c_str() && *end == '\0';
}
inline bool parse_value(const std::string& text, bool& out) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return out = true, true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return out = false, true;
  return false;
}
inline bool parse_value(const std::string& text, std::string& out) {
  out = text;
  return true;
}
inline bool parse_value(const std::string& text, std::vector<double>& out) {
  out.clear();
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    double v = 0;
    if (!parse_value(item, v)) return false;
    out.push_back(v);
  }
  return true;
}
inline bool parse_value(const std::string& text, std::vector<std::string>& out) {
  out.clear();
  std::istringstream in(text);
  std::string item;
  while (in >> item) out.push_back(item);
  return true;
}

template <typename T>
const char* type_name() {
  if constexpr (std::is_same_v<T, double>) return "a number";
  if constexpr (std::is_same_v<T, int> || std::is_same_v<T, long long>) return "an integer";
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  if constexpr (std::is_same_v<T, std::vector<double>>) return "a list of numbers";
  return "text";
}

}  // namespace detail

class Host {
 public:
  explicit Host(const cubsim_host_services* services) : s_(services) {
    if (services == nullptr || services->size < sizeof(cubsim_host_services))
      throw std::runtime_error("the host's services table is older than this plugin's SDK");
  }

  const cubsim_host_services* services() const { return s_; }
  std::string instance_name() const { return s_->instance_name(s_->host); }

  void log(int32_t level, const std::string& message) const {
    s_->log(s_->host, level, message.c_str());
  }
  void debug(const std::string& m) const { log(CUBSIM_LOG_DEBUG, m); }
  void info(const std::string& m) const { log(CUBSIM_LOG_INFO, m); }
  void warn(const std::string& m) const { log(CUBSIM_LOG_WARN, m); }
  void error(const std::string& m) const { log(CUBSIM_LOG_ERROR, m); }

  bool has_param(const char* name) const { return s_->param(s_->host, name) != nullptr; }

  template <typename T>
  T param(const char* name, const T& fallback) const {
    const char* raw = s_->param(s_->host, name);
    if (raw == nullptr) return fallback;
    return convert<T>(name, raw);
  }
  template <typename T>
  T required_param(const char* name) const {
    const char* raw = s_->param(s_->host, name);
    if (raw == nullptr)
      throw std::runtime_error("parameter '" + std::string(name) +
                               "' is required: add <param name=\"" + name +
                               "\" value=\"...\"/> to the plugin in the world file");
    return convert<T>(name, raw);
  }

  double sim_time() const { return s_->sim_time(s_->host); }
  uint64_t random_u64() const { return s_->random_u64(s_->host); }
  double random_uniform() const { return s_->random_uniform(s_->host); }
  double random_uniform(double lo, double hi) const { return lo + (hi - lo) * random_uniform(); }
  double random_normal() const { return s_->random_normal(s_->host); }

  const cubsim_scene& scene() const { return *s_->scene(s_->host); }
  int32_t find_body(const std::string& name) const { return s_->find_body(s_->host, name.c_str()); }
  int32_t find_joint(const std::string& name) const {
    return s_->find_joint(s_->host, name.c_str());
  }
  Pose body_pose(int32_t body) const {
    Pose p{};
    if (s_->body_pose(s_->host, body, p.data()) != CUBSIM_OK)
      throw std::runtime_error("no pose for body " + std::to_string(body));
    return p;
  }

  // Puts an object at a world pose, at rest (host ABI >= 1.1).
  void place_body(int32_t body, const Pose& pose) const {
    if (s_->size < offsetof(cubsim_host_services, place_body) + sizeof(s_->place_body) ||
        s_->place_body == nullptr)
      throw std::runtime_error("place_body needs a host of plugin ABI 1.1 or newer");
    const int32_t status = s_->place_body(s_->host, body, pose.data());
    if (status != CUBSIM_OK)
      throw std::runtime_error("cannot place body " + std::to_string(body) +
                               (status == CUBSIM_NOT_SUPPORTED
                                    ? ": the world has no physics backend"
                                    : ": it is a robot link, unknown, or the pose is not finite"));
  }

  // The consumers of a port now (plugins reading it, the host recording it; host ABI >= 1.2).
  int32_t port_readers(int32_t port) const { return s_->port_readers(s_->host, port); }

  // Store a JSON value under metrics.<instance>.<key> in the run's report.
  void report_json(const std::string& key, const std::string& json) const {
    s_->report(s_->host, key.c_str(), json.c_str());
  }
  void report(const std::string& key, double value) const {
    std::ostringstream out;
    out.precision(17);
    if (std::isfinite(value))
      out << value;
    else
      out << "null";
    report_json(key, out.str());
  }
  std::string output_dir() const { return s_->output_dir(s_->host); }
  void request_stop(bool failed, const std::string& reason) const {
    s_->request_stop(s_->host, failed ? 1 : 0, reason.c_str());
  }

 private:
  template <typename T>
  T convert(const char* name, const char* raw) const {
    T value{};
    if (!detail::parse_value(raw, value))
      throw std::runtime_error("parameter '" + std::string(name) + "' = '" + raw + "' is not " +
                               detail::type_name<T>());
    return value;
  }

  const cubsim_host_services* s_;
};

}  // namespace cubsim

#endif  // CUBSIM_HOST_HPP
