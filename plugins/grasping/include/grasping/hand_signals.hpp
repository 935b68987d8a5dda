// What the grasping controller reads from icub_control: the hand's six touch flags (from the
// skin Vector, by sensor name) and the finger motors' positions and speeds (from the arm state).
#ifndef GRASPING_HAND_SIGNALS_HPP
#define GRASPING_HAND_SIGNALS_HPP

#include <Eigen/Dense>
#include <cubsim/plugin.hpp>
#include <string>
#include <vector>

namespace grasping {

class HandSignals {
 public:
  HandSignals(cubsim::Plugin& plugin, const std::string& arm_state_port,
              const std::string& skin_port, std::vector<std::string> sensors,
              std::vector<std::string> motors);

  // 0/1 per sensor in the network's input order; zeros before the skin has published.
  Eigen::VectorXd touch_flags();
  int touching();
  // Degrees per finger motor in Table 16's order; empty before the arm has published.
  std::vector<double> finger_positions_deg();
  double max_finger_speed_deg();

 private:
  std::vector<size_t> indices(const std::vector<std::string>& names, const std::string& suffix,
                              const cubsim::Vector& message, const std::string& port) const;

  std::vector<std::string> sensors_, motors_;
  cubsim::Input<cubsim::Vector> arm_state_, skin_;
  std::vector<size_t> sensor_index_, position_index_, speed_index_;
};

}  // namespace grasping

#endif  // GRASPING_HAND_SIGNALS_HPP
