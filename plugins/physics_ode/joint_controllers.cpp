#include "joint_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cubsim::ode {
namespace {

// Stands for "unlimited" where ODE needs a finite motor force.
constexpr double kUnlimitedEffort = 1e6;
constexpr double kIntegralZone = 0.05;  // rad or m
constexpr double kIntegralSpeed = 0.5;  // rad/s or m/s
// The integral starts once the target has held still this long (s): longer than the period of
// a controller streaming a trajectory (icub_control: 10 ms), whose lag must not wind it up.
constexpr double kHoldBeforeIntegrating = 0.05;
// Position targets stay this far inside the joint's limits (rad or m). Held exactly at a stop,
// the stop's row and the motor's fight in QuickStep and the joint jitters by up to a degree
// (measured on the iCub's fingers at home, all at their lower stop); 0.2 deg off it, it is still.
constexpr double kStopMargin = 0.0035;

double inside_limits(const JointRecord& joint, double target) {
  if (!joint.has_limits || joint.upper - joint.lower <= 2 * kStopMargin) return target;
  return std::clamp(target, joint.lower + kStopMargin, joint.upper - kStopMargin);
}

double clamp_magnitude(double value, double limit) {
  return limit > 0 ? std::clamp(value, -limit, limit) : value;
}

}  // namespace

JointControllers::JointControllers(JointSet& joints, const PidGains& gains, bool hold_initial,
                                   Host& host)
    : joints_(joints),
      host_(host),
      warned_frozen_(joints.size(), false),
      gains_(gains),
      goals_(joints.size()) {
  if (!hold_initial) return;
  for (size_t i = 0; i < goals_.size(); ++i) {
    goals_[i].mode = CUBSIM_JOINT_MODE_POSITION;
    goals_[i].value = joints_[i].initial;
  }
}

void JointControllers::command(size_t joint, int32_t mode, double value, double ref_speed) {
  if (mode < CUBSIM_JOINT_MODE_POSITION || mode > CUBSIM_JOINT_MODE_IDLE)
    throw std::invalid_argument("physics_ode: joint '" + joints_[joint].urdf_name +
                                "' was sent unknown mode " + std::to_string(mode) +
                                "; use 0 position, 1 velocity, 2 torque or 3 idle");
  if (!std::isfinite(value))
    throw std::invalid_argument("physics_ode: joint '" + joints_[joint].urdf_name +
                                "' was sent a value that is not finite");
  if (joints_.is_frozen(joint)) warn_if_moving_frozen(joint, mode, value);
  JointGoal& goal = goals_[joint];
  if (goal.mode != mode) goal = JointGoal{};  // a new mode starts without PID history
  if (goal.value != value) goal.held_time = 0;
  goal.mode = mode;
  goal.value = value;
  goal.ref_speed = std::isfinite(ref_speed) ? ref_speed : 0.0;
}

// A frozen joint holding its position is what the freeze assumes; asking it to move is a setup
// mistake worth one warning, not a stopped run.
void JointControllers::warn_if_moving_frozen(size_t joint, int32_t mode, double value) {
  constexpr double kTolerance = 0.01;  // rad or m
  const bool holds = (mode == CUBSIM_JOINT_MODE_POSITION &&
                      std::abs(value - joints_.position(joint)) <= kTolerance) ||
                     (mode != CUBSIM_JOINT_MODE_POSITION && value == 0);
  if (holds || warned_frozen_[joint]) return;
  warned_frozen_[joint] = true;
  host_.warn("physics_ode: joint '" + joints_[joint].name +
             "' is frozen (parameter 'freeze') and stays at its initial position; a command asked "
             "it to move. Remove it from 'freeze' to move it");
}

double JointControllers::max_effort(size_t joint) const {
  const double limit = joints_[joint].effort_limit;
  return limit > 0 ? limit : kUnlimitedEffort;
}

double JointControllers::position_speed(size_t joint, double dt) {
  JointGoal& goal = goals_[joint];
  const double error = inside_limits(joints_[joint], goal.value) - joints_.position(joint);
  // Anti-windup: integrate only near a target that holds still (a streamed trajectory's lag
  // would wind it up and overshoot at the end), and let the integral alone ask for at most
  // kIntegralSpeed; far from it the proportional term does the work.
  goal.held_time += dt;
  if (std::abs(error) >= kIntegralZone)
    goal.integral = 0;  // what it learnt about the load there does not hold at the next target
  else if (goal.held_time >= kHoldBeforeIntegrating)
    goal.integral += error * dt;
  if (gains_.ki > 0)
    goal.integral =
        std::clamp(goal.integral, -kIntegralSpeed / gains_.ki, kIntegralSpeed / gains_.ki);
  const double derivative = goal.has_previous ? (error - goal.previous_error) / dt : 0.0;
  goal.previous_error = error;
  goal.has_previous = true;
  double speed = gains_.kp * error + gains_.ki * goal.integral + gains_.kd * derivative;
  speed = clamp_magnitude(speed, goal.ref_speed);
  return clamp_magnitude(speed, joints_[joint].speed_limit);
}

void JointControllers::apply(double dt) {
  joints_.begin_step();
  for (size_t i = 0; i < goals_.size(); ++i) {
    if (!joints_.is_moving(i)) continue;
    const JointRecord& joint = joints_[i];
    switch (goals_[i].mode) {
      case CUBSIM_JOINT_MODE_POSITION:
        joints_.set_motor(i, position_speed(i, dt), max_effort(i));
        continue;
      case CUBSIM_JOINT_MODE_VELOCITY:
        joints_.set_motor(i, clamp_magnitude(goals_[i].value, joint.speed_limit), max_effort(i));
        continue;
      case CUBSIM_JOINT_MODE_TORQUE:
        joints_.add_effort(i, clamp_magnitude(goals_[i].value, joint.effort_limit));
        break;
      default:
        break;
    }
    // Torque and idle: the motor only models the joint's dry friction, plus viscous damping.
    joints_.set_motor(i, 0.0, joint.friction);
    if (joint.damping > 0) joints_.add_effort(i, -joint.damping * joints_.velocity(i));
  }
}

void JointControllers::save(StateWriter& out) const {
  out.put(static_cast<uint64_t>(goals_.size()));
  for (const JointGoal& g : goals_) {
    out.put(g.mode);
    out.put(g.value);
    out.put(g.ref_speed);
    out.put(g.integral);
    out.put(g.previous_error);
    out.put(static_cast<uint8_t>(g.has_previous));
    out.put(g.held_time);
  }
}

void JointControllers::load(StateReader& in, uint32_t version) {
  const auto count = in.get<uint64_t>();
  if (count != goals_.size())
    throw std::runtime_error("physics_ode: the state holds " + std::to_string(count) +
                             " joints but this scene has " + std::to_string(goals_.size()) +
                             "; it was saved from another world");
  for (JointGoal& g : goals_) {
    g.mode = in.get<int32_t>();
    g.value = in.get<double>();
    g.ref_speed = in.get<double>();
    g.integral = in.get<double>();
    g.previous_error = in.get<double>();
    g.has_previous = in.get<uint8_t>() != 0;
    g.held_time = version >= 2 ? in.get<double>() : kHoldBeforeIntegrating;
  }
}

}  // namespace cubsim::ode
