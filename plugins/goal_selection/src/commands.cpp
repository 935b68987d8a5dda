#include "enactive/commands.hpp"

#include <stdexcept>

namespace cubsim::enactive {

std::string goal_name(Goal goal) {
  return kGoalNames[static_cast<size_t>(goal)];
}

Goal goal_from_name(const std::string& name) {
  for (int g = 0; g < kGoalCount; ++g)
    if (name == kGoalNames[g]) return static_cast<Goal>(g);
  throw std::invalid_argument("no goal '" + name + "': use idle, reach, grasp or drop");
}

std::string ObjectName::text() const {
  return shape == "bear" ? "teddy bear" : colour + " " + shape;
}

const std::vector<ObjectName>& object_names() {
  static const std::vector<ObjectName> names{{"blue", "ball"},  {"red", "ball"}, {"green", "ball"},
                                             {"blue", "cube"},  {"red", "cube"}, {"green", "cube"},
                                             {"yellow", "bear"}};
  return names;
}

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = [] {
    std::vector<Command> out;
    for (const ObjectName& o : object_names()) {
      const std::string name = o.text();
      out.push_back({name, Goal::Idle, o});
      out.push_back({"reach " + name, Goal::Reach, o});
      out.push_back({"grasp " + name, Goal::Grasp, o});
      out.push_back({"drop " + name + " into basket", Goal::Drop, o});
    }
    return out;
  }();
  return commands;
}

std::optional<Command> parse_command(const std::string& text) {
  for (const Command& c : all_commands())
    if (c.text == text) return c;
  return std::nullopt;
}

}  // namespace cubsim::enactive
