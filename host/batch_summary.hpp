// The summary of a results file: episodes by status, and mean, standard deviation, min and max
// of every numeric metric (nested metrics flattened to "instance.key"), with true counts of
// every boolean metric (success flags).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace cubsim::host {

struct MetricStatistics {
  size_t count = 0;
  double mean = 0, sd = 0, min = 0, max = 0;
};

struct BatchSummary {
  std::map<std::string, size_t> statuses;                  // "ok" -> 18, "failed" -> 2, ...
  std::map<std::string, MetricStatistics> numbers;         // over episodes that finished ok
  std::map<std::string, std::pair<size_t, size_t>> flags;  // true count, episodes
};

BatchSummary summarise(const std::vector<nlohmann::json>& results);
void print_summary(std::ostream& out, const BatchSummary& summary);

}  // namespace cubsim::host
