#include "effort_limits.hpp"

#include <stdexcept>

#include "freeze_plan.hpp"

namespace cubsim::ode {

void apply_effort_limits(const std::vector<JointRule>& rules, JointSet& joints) {
  std::vector<bool> used(rules.size(), false);
  for (size_t j = 0; j < joints.size(); ++j) {
    if (!joints.is_moving(j) || joints.is_frozen(j)) continue;
    bool applied = false;
    for (size_t r = 0; r < rules.size(); ++r) {
      if (!matches_glob(rules[r].pattern, joints[j].name)) continue;
      used[r] = true;
      if (applied) continue;
      applied = true;
      joints.set_effort_limit(j, rules[r].value);
    }
  }
  for (size_t r = 0; r < rules.size(); ++r)
    if (!used[r])
      throw std::invalid_argument("physics_ode: parameter 'effort_limits' pattern '" +
                                  rules[r].pattern +
                                  "' matches no moving joint; joints are named <robot>/<joint>, "
                                  "e.g. icub/r_index_1 (frozen joints have no motor)");
}

}  // namespace cubsim::ode
