#include "settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cubsim::ode {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("physics_ode: " + what);
}

PidGains read_gains(Plugin& plugin) {
  const PidGains defaults;
  const auto values =
      plugin.param<std::vector<double>>("position_gains", {defaults.kp, defaults.ki, defaults.kd});
  require(values.size() == 3 && values[0] >= 0 && values[1] >= 0 && values[2] >= 0,
          "parameter 'position_gains' must be three numbers >= 0, \"kp ki kd\" (e.g. \"20 1 0\")");
  return {values[0], values[1], values[2]};
}

bool read_solver(Plugin& plugin) {
  const auto solver = plugin.param<std::string>("solver", "quickstep");
  require(solver == "quickstep" || solver == "full",
          "parameter 'solver' is '" + solver + "'; use \"quickstep\" or \"full\"");
  return solver == "quickstep";
}

bool read_initial_mode(Plugin& plugin) {
  const auto mode = plugin.param<std::string>("initial_mode", "idle");
  require(mode == "idle" || mode == "position",
          "parameter 'initial_mode' is '" + mode + "'; use \"idle\" or \"position\"");
  return mode == "position";
}

// A "PATTERN=VALUE ..." joint parameter's allowed values, for its checks and messages.
struct RuleValues {
  const char* parameter;
  double max;           // a larger value is a typo
  const char* meaning;  // "an inertia in (0, 10] kg m^2"
  const char* example;  // "icub/r_index_*=0.001"
};

// Larger than any robot link's own inertia by orders of magnitude.
constexpr RuleValues kArmatureValues{"armature", 10.0, "an inertia in (0, 10] kg m^2",
                                     "icub/r_index_*=0.001"};
// Larger than any motor of a child-sized robot (the iCub's hip gives 60 N m).
constexpr RuleValues kEffortValues{
    "effort_limits", 1000.0, "a torque (N m) or force (N) in (0, 1000]", "icub/r_index_*=0.5"};

double parse_rule_value(const RuleValues& allowed, const std::string& entry,
                        const std::string& value) {
  const std::string wrong = std::string("physics_ode: parameter '") + allowed.parameter +
                            "' entry '" + entry + "' has value '" + value + "'; give " +
                            allowed.meaning + ", e.g. \"" + allowed.example + "\"";
  size_t used = 0;
  double number = 0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument(wrong);
  }
  if (used != value.size() || !std::isfinite(number) || number <= 0 || number > allowed.max)
    throw std::invalid_argument(wrong);
  return number;
}

// "PATTERN=VALUE ...": throws naming a malformed entry or value.
std::vector<JointRule> parse_joint_rules(const RuleValues& allowed, const std::string& text) {
  std::vector<JointRule> rules;
  std::istringstream words(text);
  for (std::string entry; words >> entry;) {
    const size_t equals = entry.find('=');
    if (equals == std::string::npos || equals == 0)
      throw std::invalid_argument(std::string("physics_ode: parameter '") + allowed.parameter +
                                  "' entry '" + entry + "' is not PATTERN=VALUE; give e.g. \"" +
                                  allowed.example + "\"");
    rules.push_back(
        {entry.substr(0, equals), parse_rule_value(allowed, entry, entry.substr(equals + 1))});
  }
  return rules;
}

// The coarser step where no robot link touches or nears an object: off unless asked for.
void read_free_substeps(Plugin& plugin, Settings& s) {
  s.free_substeps = plugin.param("free_substeps", s.substeps);
  require(s.free_substeps >= 1 && s.free_substeps <= s.substeps,
          "parameter 'free_substeps' is " + std::to_string(s.free_substeps) +
              "; it must be 1 to 'substeps' (" + std::to_string(s.substeps) +
              "): the ODE steps per physics step while no robot link touches or nears a world "
              "object (= substeps: always the fine step)");
  s.free_margin = plugin.param("free_margin", s.free_margin);
  require(std::isfinite(s.free_margin) && s.free_margin >= 0 && s.free_margin < 1,
          "parameter 'free_margin' is " + std::to_string(s.free_margin) +
              "; it must be a distance in [0, 1) metres: a robot link this close to a world "
              "object gets the fine step (0 = only contacts)");
  s.free_hold = plugin.param("free_hold", s.free_hold);
  require(std::isfinite(s.free_hold) && s.free_hold >= 0 && s.free_hold <= 10,
          "parameter 'free_hold' is " + std::to_string(s.free_hold) +
              "; it must be 0 to 10 seconds: how long the fine step lasts after a robot link "
              "last touched or neared a world object");
  s.free_speed = plugin.param("free_speed", s.free_speed);
  require(std::isfinite(s.free_speed) && s.free_speed > 0,
          "parameter 'free_speed' is " + std::to_string(s.free_speed) +
              "; it must be > 0 m/s: a world object moving faster (falling, toppling, rolling) "
              "keeps the fine step");
}

// Longer than any ODE step that integrates a robot stably: a bigger value is a unit mistake.
constexpr double kMaxReferenceStep = 0.1;  // s

void read_reference_step(Plugin& plugin, Settings& s) {
  s.reference_step = plugin.param("reference_step", s.reference_step);
  require(std::isfinite(s.reference_step) && s.reference_step >= 0 &&
              s.reference_step <= kMaxReferenceStep,
          "parameter 'reference_step' is " + std::to_string(s.reference_step) +
              "; it must be 0 to 0.1 seconds: the ODE step at which 'erp', 'cfm' and 'soft_cfm' "
              "were tuned, e.g. 0.001 (steps of another length then get the same stiffness and "
              "damping; 0 = the values as given at every step)");
}

}  // namespace

Settings read_settings(Plugin& plugin) {
  Settings s;
  s.step = plugin.param("step", s.step);
  require(s.step > 0, "parameter 'step' must be > 0 seconds");
  s.substeps = plugin.param("substeps", s.substeps);
  require(s.substeps >= 1 && s.substeps <= 1000, "parameter 'substeps' must be 1 to 1000");
  read_free_substeps(plugin, s);
  s.quickstep = read_solver(plugin);
  s.iterations = plugin.param("iterations", s.iterations);
  require(s.iterations >= 1, "parameter 'iterations' must be >= 1");
  s.untouched_iterations = plugin.param("untouched_iterations", s.iterations);
  require(s.untouched_iterations >= 1 && s.untouched_iterations <= s.iterations,
          "parameter 'untouched_iterations' must be 1 to 'iterations' (" +
              std::to_string(s.iterations) +
              "): the QuickStep iterations where no robot link touches a world object");
  s.object_iterations = plugin.param("object_iterations", s.untouched_iterations);
  require(s.object_iterations >= 1 && s.object_iterations <= s.iterations,
          "parameter 'object_iterations' must be 1 to 'iterations' (" +
              std::to_string(s.iterations) +
              "): the QuickStep iterations for objects that no robot link touches");
  s.touch_margin = plugin.param("touch_margin", s.touch_margin);
  require(s.touch_margin >= 0 && s.touch_margin < 1,
          "parameter 'touch_margin' must be a distance in [0, 1) metres: a robot link this close "
          "to a world object is solved as touching it (0 = only contacts count)");
  std::istringstream full(plugin.param<std::string>("full_iterations", ""));
  for (std::string pattern; full >> pattern;) s.full_iterations.push_back(pattern);
  std::istringstream direct(plugin.param<std::string>("direct_joints", ""));
  for (std::string pattern; direct >> pattern;) s.direct_joints.push_back(pattern);
  s.solver_log = plugin.param("solver_log", s.solver_log);
  s.sor_w = plugin.param("sor_w", s.sor_w);
  require(
      s.sor_w > 0 && s.sor_w < 2,
      "parameter 'sor_w' (QuickStep's over-relaxation) must be in (0, 2); ODE's default is 1.3");
  s.touched_sor_w = plugin.param("touched_sor_w", s.sor_w);
  require(s.touched_sor_w > 0 && s.touched_sor_w < 2,
          "parameter 'touched_sor_w' (QuickStep's over-relaxation for islands where a robot "
          "touches an object) must be in (0, 2); by default it is 'sor_w'");
  require(s.quickstep || s.touched_sor_w == s.sor_w,
          "parameter 'touched_sor_w' needs solver=\"quickstep\" (the full solver does not "
          "relax)");
  s.erp = plugin.param("erp", s.erp);
  require(s.erp >= 0 && s.erp <= 1, "parameter 'erp' must be in [0, 1]");
  s.cfm = plugin.param("cfm", s.cfm);
  require(s.cfm >= 0, "parameter 'cfm' must be >= 0");
  read_reference_step(plugin, s);
  s.mu = plugin.param("mu", s.mu);
  require(s.mu >= 0, "parameter 'mu' must be >= 0");
  s.bounce = plugin.param("bounce", s.bounce);
  require(s.bounce >= 0 && s.bounce <= 1, "parameter 'bounce' must be in [0, 1]");
  s.surface_layer = plugin.param("surface_layer", s.surface_layer);
  require(s.surface_layer >= 0, "parameter 'surface_layer' must be >= 0 metres");
  s.soft_cfm = plugin.param("soft_cfm", s.soft_cfm);
  require(s.soft_cfm >= 0, "parameter 'soft_cfm' must be >= 0");
  s.rolling_friction = plugin.param("rolling_friction", s.rolling_friction);
  require(s.rolling_friction >= 0 && s.rolling_friction < 1,
          "parameter 'rolling_friction' must be a length in [0, 1) metres (e.g. 0.002 for a "
          "ball on a table; 0 = off)");
  s.spinning_friction = plugin.param("spinning_friction", s.rolling_friction);
  require(s.spinning_friction >= 0 && s.spinning_friction < 1,
          "parameter 'spinning_friction' must be a length in [0, 1) metres (default: "
          "rolling_friction)");
  s.auto_disable = plugin.param("auto_disable", s.auto_disable);
  s.auto_disable_linear = plugin.param("auto_disable_linear", s.auto_disable_linear);
  require(s.auto_disable_linear > 0, "parameter 'auto_disable_linear' must be > 0 m/s");
  s.auto_disable_angular = plugin.param("auto_disable_angular", s.auto_disable_angular);
  require(s.auto_disable_angular > 0, "parameter 'auto_disable_angular' must be > 0 rad/s");
  s.auto_disable_time = plugin.param("auto_disable_time", s.auto_disable_time);
  require(s.auto_disable_time > 0, "parameter 'auto_disable_time' must be > 0 seconds");
  const bool split = s.untouched_iterations < s.iterations || s.object_iterations < s.iterations ||
                     s.touched_sor_w != s.sor_w;
  require(!(s.auto_disable && split),
          "parameter 'auto_disable' cannot be combined with 'untouched_iterations' or "
          "'object_iterations' below 'iterations': solving the kinds of island apart restarts "
          "every object's rest timer; drop one of them");
  require(!(s.auto_disable && !s.direct_joints.empty()),
          "parameter 'auto_disable' cannot be combined with 'direct_joints': solving the direct "
          "islands apart restarts every object's rest timer; drop one of them");
  require(!(s.auto_disable && s.free_substeps < s.substeps),
          "parameter 'auto_disable' cannot be combined with 'free_substeps' below 'substeps': "
          "its rest time is counted in ODE steps of one length; drop one of them");
  require(s.quickstep || s.direct_joints.empty(),
          "parameter 'direct_joints' needs solver=\"quickstep\" (with solver=\"full\" every "
          "island is solved by the direct solver already)");
  require(s.quickstep || !split,
          "parameters 'untouched_iterations' and 'object_iterations' need solver=\"quickstep\" "
          "(the full solver has no iterations)");
  s.max_contacts = plugin.param("max_contacts", s.max_contacts);
  require(s.max_contacts >= 1 && s.max_contacts <= 64, "parameter 'max_contacts' must be 1 to 64");
  s.max_speed = plugin.param("max_speed", s.max_speed);
  require(s.max_speed > 0, "parameter 'max_speed' must be > 0 m/s");
  s.position_gains = read_gains(plugin);
  s.self_collision = plugin.param("self_collision", s.self_collision);
  s.hold_initial = read_initial_mode(plugin);
  std::istringstream freeze(plugin.param<std::string>("freeze", ""));
  for (std::string pattern; freeze >> pattern;) s.freeze.push_back(pattern);
  s.armature = parse_joint_rules(kArmatureValues, plugin.param<std::string>("armature", ""));
  s.effort_limits =
      parse_joint_rules(kEffortValues, plugin.param<std::string>("effort_limits", ""));
  std::istringstream pairs(plugin.param<std::string>("self_collide", ""));
  bool second = false;
  for (std::string word; pairs >> word;) {
    if (word == "|") {
      require(!second, "parameter 'self_collide' has more than one '|'; give \"A... | B...\"");
      second = true;
      continue;
    }
    (second ? s.self_collide_b : s.self_collide_a).push_back(word);
  }
  require(
      s.self_collide_a.empty() == s.self_collide_b.empty() && (s.self_collide_a.empty() || second),
      "parameter 'self_collide' must be two lists of body name patterns separated by ' | ', "
      "e.g. \"icub/l_hand icub/r_hand | icub/chest icub/root_link\"");
  return s;
}

}  // namespace cubsim::ode
