#include "reaching/babbling_plan.hpp"

#include <stdexcept>
#include <string>

namespace reaching {

Range default_babbling_box() {
  Range box{Eigen::VectorXd(5), Eigen::VectorXd(5)};
  box.low << -70, 5, 10, 25, 30;
  box.high << 0, 60, 50, 100, 60;
  return box;
}

void check_babbling_box(const Range& box, const Range& limits,
                        const std::array<std::string, 5>& motors) {
  box.check("babbling box (babble_low, babble_high)");
  for (int j = 0; j < 5; ++j)
    if (box.low[j] < limits.low[j] - 1e-6 || box.high[j] > limits.high[j] + 1e-6)
      throw std::invalid_argument(
          "babbling box for " + motors[j] + " [" + std::to_string(box.low[j]) + ", " +
          std::to_string(box.high[j]) + "] deg leaves the joint's limits [" +
          std::to_string(limits.low[j]) + ", " + std::to_string(limits.high[j]) + "] deg");
}

Eigen::VectorXd random_posture(const Range& box, const std::function<double()>& uniform01) {
  Eigen::VectorXd unit(box.low.size());
  for (Eigen::Index j = 0; j < unit.size(); ++j) unit[j] = uniform01();
  return box.denormalise(unit);
}

std::vector<Eigen::VectorXd> babbling_postures(const Range& box, int count,
                                               const std::function<double()>& uniform01) {
  std::vector<Eigen::VectorXd> unit;
  for (int i = 0; i < count; ++i) unit.push_back(box.normalise(random_posture(box, uniform01)));
  std::vector<Eigen::VectorXd> ordered;
  std::vector<bool> used(unit.size(), false);
  size_t here = 0;
  for (size_t n = 0; n < unit.size(); ++n) {
    used[here] = true;
    ordered.push_back(box.denormalise(unit[here]));
    double nearest = 1e300;
    size_t next = here;
    for (size_t i = 0; i < unit.size(); ++i)
      if (!used[i]) {
        const double d = (unit[i] - unit[here]).squaredNorm();
        if (d < nearest) nearest = d, next = i;
      }
    here = next;
  }
  return ordered;
}

}  // namespace reaching
