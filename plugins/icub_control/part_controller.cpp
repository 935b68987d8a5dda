#include "part_controller.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace icub {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kFields[] = {"position", "velocity", "torque", "done"};
}  // namespace

PartController::PartController(cubsim::Plugin& plugin, const std::string& robot,
                               const PartInfo& part, const MotorMap& map,
                               const ControlSettings& settings,
                               const std::vector<std::string>& clients)
    : host_(plugin.host()),
      part_(part),
      map_(map),
      settings_(settings),
      state_(plugin.output<cubsim::Vector>("/" + robot + "/" + part.name + "/state")) {
  const std::string base = "/" + robot + "/" + part.name + "/command";
  commands_.push_back({base, plugin.input<cubsim::JointCommand>(base)});
  for (const std::string& client : clients)
    commands_.push_back(
        {base + "/" + client, plugin.input<cubsim::JointCommand>(base + "/" + client)});
  for (const char* field : kFields)
    for (size_t m : part_.motors) message_.names.push_back(map_.motors()[m].name + "." + field);
  message_.values.assign(message_.names.size(), 0.0);
}

void PartController::take_command(std::vector<MotorGoal>& goals, const Eigen::VectorXd& measured,
                                  double t) {
  for (CommandPort& port : commands_) {
    auto received = port.input.take_new();
    if (!received) continue;
    try {
      apply(received->payload, goals, measured, t);
    } catch (const std::exception& e) {
      host_.warn("icub_control: ignored a command on " + port.name + ": " + e.what());
    }
  }
}

void PartController::apply(const cubsim::JointCommand& c, std::vector<MotorGoal>& goals,
                           const Eigen::VectorXd& measured, double t) {
  const size_t count = c.values.size();
  if (c.names.empty() && count != part_.motors.size())
    throw std::invalid_argument("it has " + std::to_string(count) + " values without names; the " +
                                part_.name + " has " + std::to_string(part_.motors.size()) +
                                " motors (send one value per motor, or name the motors)");
  if (c.modes.size() != count || (!c.names.empty() && c.names.size() != count) ||
      (!c.ref_speed.empty() && c.ref_speed.size() != count))
    throw std::invalid_argument("its names, modes, values and ref_speed differ in length");
  for (size_t i = 0; i < count; ++i)
    if (!std::isfinite(c.values[i]))
      throw std::invalid_argument("value " + std::to_string(i) + " is not a finite number");
  for (size_t i = 0; i < count; ++i) {
    const size_t slot = c.names.empty() ? i : motor_slot(c.names[i]);
    const size_t m = part_.motors[slot];
    MotorGoal& goal = goals[m];
    const double here = measured[static_cast<Eigen::Index>(m)];
    switch (c.modes[i]) {
      case CUBSIM_JOINT_MODE_POSITION: {
        const double speed =
            c.ref_speed.empty() || !(c.ref_speed[i] > 0) ? settings_.ref_speed_deg : c.ref_speed[i];
        move(goal, m, c.values[i] * kDeg, speed * kDeg, t, here);
        break;
      }
      case CUBSIM_JOINT_MODE_VELOCITY:
        if (!goal.drives_position()) goal.reference = here;
        goal.mode = CUBSIM_JOINT_MODE_VELOCITY;
        goal.speed = c.values[i] * kDeg;
        break;
      case CUBSIM_JOINT_MODE_TORQUE:
        goal.mode = CUBSIM_JOINT_MODE_TORQUE;
        goal.torque = c.values[i];
        break;
      case CUBSIM_JOINT_MODE_IDLE:
        goal.mode = CUBSIM_JOINT_MODE_IDLE;
        break;
      default:
        throw std::invalid_argument("mode " + std::to_string(c.modes[i]) + " of motor " +
                                    map_.motors()[m].name +
                                    " is unknown (use POSITION, VELOCITY, TORQUE or IDLE)");
    }
  }
}

void PartController::move(MotorGoal& goal, size_t motor, double target, double mean_speed, double t,
                          double measured) const {
  const MotorInfo& info = map_.motors()[motor];
  // A move that replaces a running one starts where that one is now, not where its reference
  // was last tick: a stream of commands (one per tick) must not restart from a stale point
  // and stall there.
  const double from = goal.mode == CUBSIM_JOINT_MODE_POSITION ? goal.trajectory.position(t)
                      : goal.drives_position()                ? goal.reference
                                                              : measured;
  const double to = std::clamp(target, info.lower, info.upper);
  double duration = std::abs(to - from) / mean_speed;
  if (info.max_speed > 0)  // the trajectory's peak must stay within the joints' speed limits
    duration =
        std::max(duration, MinimumJerk::kPeakToMeanSpeed * std::abs(to - from) / info.max_speed);
  goal.mode = CUBSIM_JOINT_MODE_POSITION;
  goal.trajectory = MinimumJerk(from, to, t, duration);
  goal.reference = from;
}

size_t PartController::motor_slot(const std::string& name) const {
  for (size_t i = 0; i < part_.motors.size(); ++i)
    if (map_.motors()[part_.motors[i]].name == name) return i;
  throw std::invalid_argument("motor '" + name + "' is not in the " + part_.name);
}

void PartController::publish(const std::vector<MotorGoal>& goals, const Eigen::VectorXd& position,
                             const Eigen::VectorXd& velocity, const Eigen::VectorXd& torque,
                             double t) {
  const size_t n = part_.motors.size();
  for (size_t i = 0; i < n; ++i) {
    const auto m = static_cast<Eigen::Index>(part_.motors[i]);
    const MotorGoal& goal = goals[part_.motors[i]];
    bool done = true;
    if (goal.mode == CUBSIM_JOINT_MODE_POSITION)
      done = goal.trajectory.finished(t) && std::abs(position[m] - goal.trajectory.target()) <=
                                                settings_.done_tolerance_deg * kDeg;
    message_.values[i] = position[m] / kDeg;
    message_.values[n + i] = velocity[m] / kDeg;
    message_.values[2 * n + i] = torque[m];
    message_.values[3 * n + i] = done ? 1.0 : 0.0;
  }
  state_.publish(message_);
}

}  // namespace icub
