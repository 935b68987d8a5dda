// The enactive experiment's language (thesis Tables 20 and 21): seven objects, and for each its
// bare name and the commands "reach X", "grasp X" and "drop X into basket" — 28 in all — with the
// goal each one asks for.
#ifndef CUBSIM_ENACTIVE_COMMANDS_HPP
#define CUBSIM_ENACTIVE_COMMANDS_HPP

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace cubsim::enactive {

// The goal selection network's four outputs, in output order.
enum class Goal { Idle = 0, Reach = 1, Grasp = 2, Drop = 3 };
inline constexpr int kGoalCount = 4;
inline constexpr std::array<const char*, kGoalCount> kGoalNames{"idle", "reach", "grasp", "drop"};

std::string goal_name(Goal goal);
// Throws std::invalid_argument naming the four goals when `name` is none of them.
Goal goal_from_name(const std::string& name);

struct ObjectName {
  std::string colour;        // a vision colour class: blue, red, green; yellow for the teddy bear
  std::string shape;         // ball, cube or bear
  std::string text() const;  // "blue cube", "teddy bear"
};

struct Command {
  std::string text;  // as spoken: "drop blue cube into basket"
  Goal goal;
  ObjectName object;
};

// The seven objects of Table 20, in table order.
const std::vector<ObjectName>& object_names();
// The 28 commands of Table 21: per object, the bare name, reach, grasp, drop.
const std::vector<Command>& all_commands();
// The command a recognised text is, or nothing for any other text.
std::optional<Command> parse_command(const std::string& text);

}  // namespace cubsim::enactive

#endif  // CUBSIM_ENACTIVE_COMMANDS_HPP
