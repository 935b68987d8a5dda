#include "batch_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace cubsim::host {

namespace {

// Metric leaves by dotted name; arrays are left out (a position is not one number).
void flatten(const nlohmann::json& value, const std::string& name,
             std::map<std::string, nlohmann::json>& leaves) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items())
      flatten(child, name.empty() ? key : name + "." + key, leaves);
  } else if (value.is_number() || value.is_boolean()) {
    leaves[name] = value;
  }
}

MetricStatistics statistics(const std::vector<double>& values) {
  MetricStatistics s;
  s.count = values.size();
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = s.count > 1 ? std::sqrt(squares / static_cast<double>(s.count - 1)) : 0.0;
  return s;
}

}  // namespace

BatchSummary summarise(const std::vector<nlohmann::json>& results) {
  BatchSummary summary;
  std::map<std::string, std::vector<double>> numbers;
  for (const auto& result : results) {
    ++summary.statuses[result.value("status", "unknown")];
    if (result.value("status", "") != "ok") continue;
    std::map<std::string, nlohmann::json> leaves;
    flatten(result.value("metrics", nlohmann::json::object()), "", leaves);
    leaves["wall_time_s"] = result.value("wall_time_s", 0.0);
    for (const auto& [name, value] : leaves) {
      if (value.is_boolean()) {
        auto& [yes, of] = summary.flags[name];
        yes += value.get<bool>() ? 1 : 0;
        ++of;
      } else {
        numbers[name].push_back(value.get<double>());
      }
    }
  }
  for (const auto& [name, values] : numbers) summary.numbers[name] = statistics(values);
  return summary;
}

void print_summary(std::ostream& out, const BatchSummary& summary) {
  size_t total = 0;
  std::string counts;
  for (const auto& [status, n] : summary.statuses) {
    total += n;
    counts += fmt::format("  {} {}", status, n);
  }
  out << fmt::format("{} episodes:{}\n", total, counts);
  if (summary.numbers.empty() && summary.flags.empty()) return;
  size_t width = 6;
  for (const auto& [name, s] : summary.numbers) width = std::max(width, name.size());
  for (const auto& [name, f] : summary.flags) width = std::max(width, name.size());
  out << fmt::format("{:<{}}  {:>5}  {:>12}  {:>12}  {:>12}  {:>12}\n", "metric", width, "n",
                     "mean", "sd", "min", "max");
  for (const auto& [name, s] : summary.numbers)
    out << fmt::format("{:<{}}  {:>5}  {:>12.6g}  {:>12.6g}  {:>12.6g}  {:>12.6g}\n", name, width,
                       s.count, s.mean, s.sd, s.min, s.max);
  for (const auto& [name, f] : summary.flags)
    out << fmt::format("{:<{}}  {:>5}  {} of {} true\n", name, width, f.second, f.first, f.second);
}

}  // namespace cubsim::host
