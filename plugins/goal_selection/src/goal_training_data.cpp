#include "enactive/goal_training_data.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cubsim::enactive {

std::vector<std::vector<SeenObject>> read_recorded_objects(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in)
    throw std::runtime_error("cannot read " + csv.string() +
                             " (record /vision/objects with port_recorder first)");
  std::vector<std::vector<SeenObject>> frames;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 || line.empty()) continue;  // the header
    std::vector<double> values;
    std::istringstream cells(line);
    std::string cell;
    try {
      while (std::getline(cells, cell, ',')) values.push_back(std::stod(cell));
      values.erase(values.begin());  // the time stamp
      frames.push_back(parse_seen_objects(values));
    } catch (const std::exception& e) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  if (frames.empty()) throw std::runtime_error(csv.string() + " holds no /vision/objects rows");
  return frames;
}

ObjectViews object_views(const std::vector<std::vector<SeenObject>>& frames,
                         const std::vector<std::string>& colours, int stride) {
  ObjectViews views;
  std::map<std::string, int> seen;
  for (const std::vector<SeenObject>& frame : frames)
    for (const ObjectName& name : object_names())
      if (auto i = select_object(frame, colours, name))
        if (seen[name.text()]++ % std::max(stride, 1) == 0)
          views[name.text()].push_back(attention_features(frame[*i], frame.size()));
  std::string missing;
  for (const ObjectName& name : object_names())
    if (!views.count(name.text())) missing += (missing.empty() ? "" : ", ") + name.text();
  if (!missing.empty())
    throw std::runtime_error("the recording never shows: " + missing +
                             " (record the enactive scene with all seven objects in view)");
  return views;
}

std::vector<GoalSample> goal_samples(const std::map<std::string, Eigen::Vector2d>& pbs,
                                     const ObjectViews& views) {
  std::vector<GoalSample> samples;
  for (const Command& c : all_commands()) {
    const auto pb = pbs.find(c.text);
    if (pb == pbs.end())
      throw std::runtime_error("the speech model has no word '" + c.text +
                               "' (train it on the commands vocabulary)");
    for (const auto& features : views.at(c.object.text()))
      samples.push_back({c.text, goal_input(features, pb->second), c.goal});
  }
  return samples;
}

}  // namespace cubsim::enactive
