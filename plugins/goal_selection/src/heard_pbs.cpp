#include "enactive/heard_pbs.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace cubsim::enactive {

namespace {

constexpr const char* kHeader = "command,voice,heard,rejected,pb1,pb2";

HeardPb parse_row(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (cells.size() != 6)
    throw std::runtime_error("a row needs 6 cells (" + std::string(kHeader) + "), not " +
                             std::to_string(cells.size()));
  if (!parse_command(cells[0])) throw std::runtime_error("'" + cells[0] + "' is not a command");
  HeardPb row{cells[0], cells[1], cells[2], cells[3] != "0", {}};
  row.pb = {std::stod(cells[4]), std::stod(cells[5])};
  return row;
}

const Command& command_of(const std::string& text) {
  for (const Command& c : all_commands())
    if (c.text == text) return c;
  throw std::runtime_error("'" + text + "' is not one of the 28 commands");
}

}  // namespace

void write_heard_pbs(const std::filesystem::path& csv, const std::vector<HeardPb>& rows) {
  std::ofstream out(csv);
  if (!out) throw std::runtime_error("cannot write " + csv.string());
  out << kHeader << '\n';
  out.precision(9);
  for (const HeardPb& r : rows)
    out << r.command << ',' << r.voice << ',' << r.heard << ',' << (r.rejected ? 1 : 0) << ','
        << r.pb[0] << ',' << r.pb[1] << '\n';
  if (!out) throw std::runtime_error("writing " + csv.string() + " failed");
}

std::vector<HeardPb> read_heard_pbs(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in)
    throw std::runtime_error("cannot read " + csv.string() +
                             " (record the heard PBs with goal_selection_pbs first)");
  std::vector<HeardPb> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (number == 1) {
      if (line != kHeader)
        throw std::runtime_error(csv.string() + ": the header must be '" + kHeader + "'");
      continue;
    }
    try {
      rows.push_back(parse_row(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  if (rows.empty()) throw std::runtime_error(csv.string() + " holds no heard PBs");
  return rows;
}

std::vector<GoalSample> heard_pb_samples(const std::vector<HeardPb>& rows, const ObjectViews& views,
                                         int views_per_pb) {
  std::vector<GoalSample> samples;
  std::map<std::string, size_t> next_view;
  for (const HeardPb& r : rows) {
    if (!r.acted_on()) continue;
    const Command& c = command_of(r.command);
    const auto& seen = views.at(c.object.text());
    for (int k = 0; k < views_per_pb; ++k) {
      const size_t v = next_view[c.object.text()]++ % seen.size();
      samples.push_back({c.text, goal_input(seen[v], r.pb), c.goal});
    }
  }
  return samples;
}

HeardPbCheck check_heard_pbs(const GoalNetwork& network, const std::vector<HeardPb>& rows,
                             const ObjectViews& views) {
  HeardPbCheck check;
  long pairs = 0, right = 0;
  for (const HeardPb& r : rows) {
    if (!r.acted_on()) continue;
    const Command& c = command_of(r.command);
    ++check.pbs;
    int wrong_views = 0;
    Goal wrong_goal = c.goal;
    for (const auto& features : views.at(c.object.text())) {
      const Goal g = network.select(goal_input(features, r.pb));
      ++pairs;
      if (g == c.goal)
        ++right;
      else
        ++wrong_views, wrong_goal = g;
    }
    if (wrong_views > 0) {
      ++check.pbs_wrong;
      check.wrong.push_back(c.text + " (" + r.voice + "): " + goal_name(wrong_goal) + " in " +
                            std::to_string(wrong_views) + " views");
    }
  }
  check.accuracy = pairs ? static_cast<double>(right) / static_cast<double>(pairs) : 0.0;
  return check;
}

}  // namespace cubsim::enactive
