// icub_probe: an experiment plugin that drives icub_control through its part ports and reports
// what the robot did as metrics, for the tests in this folder to check. Scenarios (param
// "scenario"):
//   sweep     every motor to 1 deg inside its lower limit, then inside its upper limit
//   couplings coupled hand and eye motors to mid-range targets; reports the driven joints
//   hold      the home posture for 60 s; reports the largest drift
//   inertial  averages /icub/inertial after the head has settled
//   touch     pitches the torso forward so the left fingertips press a box; reports the skin
#include <cmath>
#include <cubsim/plugin.hpp>
#include <map>
#include <numbers>
#include <sstream>

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSettle = 3.0;  // s: icub_control reaches home within its home_time (2 s)

struct Part {
  std::string name;
  std::vector<std::string> motors;
  std::vector<double> lower, upper;  // deg
  cubsim::Input<cubsim::Vector> state;
  cubsim::Output<cubsim::JointCommand> command;
};

std::string json_number(double v) {
  std::ostringstream out;
  out.precision(10);
  out << (std::isfinite(v) ? v : -1.0);
  return out.str();
}

class IcubProbe : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    scenario_ = param<std::string>("scenario", "sweep");
    hold_time_ = param<double>("hold_time", 60.0);
    const cubsim_scene& scene = host().scene();
    for (uint32_t p = 0; p < scene.part_count; ++p) {
      const cubsim_part& part = scene.parts[p];
      Part info{part.name,
                {},
                {},
                {},
                input<cubsim::Vector>("/icub/" + std::string(part.name) + "/state"),
                output<cubsim::JointCommand>("/icub/" + std::string(part.name) + "/command")};
      for (uint32_t m = 0; m < part.motor_count; ++m) {
        info.motors.push_back(part.motors[m].name);
        info.lower.push_back(part.motors[m].lower / kDeg);
        info.upper.push_back(part.motors[m].upper / kDeg);
      }
      parts_.push_back(std::move(info));
    }
    joints_ = input<cubsim::JointState>("/icub/state");
    skin_left_ = input<cubsim::Vector>("/icub/skin/left_hand");
    skin_right_ = input<cubsim::Vector>("/icub/skin/right_hand");
    inertial_ = input<cubsim::Vector>("/icub/inertial");
  }

  void step(double t, double) override {
    check_joint_limits();
    if (scenario_ == "sweep") sweep(t);
    if (scenario_ == "couplings") couplings(t);
    if (scenario_ == "hold") hold(t);
    if (scenario_ == "inertial") inertial(t);
    if (scenario_ == "touch") touch(t);
  }

 private:
  // ------------------------------------------------------------ scenarios
  void sweep(double t) {
    if (phase_ == 0 && t >= kSettle)
      command_all([](const Part& p, size_t i) { return p.lower[i] + 1; }), phase_ = 1;
    if (phase_ == 1 && t >= kSettle + 6) {
      report_errors("lower", [](const Part& p, size_t i) { return p.lower[i] + 1; });
      command_all([](const Part& p, size_t i) { return p.upper[i] - 1; });
      phase_ = 2;
    }
    if (phase_ == 2 && t >= kSettle + 12) {
      report_errors("upper", [](const Part& p, size_t i) { return p.upper[i] - 1; });
      finish();
    }
  }

  void couplings(double t) {
    if (phase_ == 0 && t >= kSettle) {
      command_part("left_arm", {{"l_hand_finger", 30},
                                {"l_thumb_distal", 90},
                                {"l_index_distal", 90},
                                {"l_pinky", 135}});
      command_part("head", {{"eyes_version", 20}, {"eyes_vergence", 10}});
      phase_ = 1;
    }
    if (phase_ == 1 && t >= kSettle + 4) {
      auto state = joints_.latest();
      std::string json = "{";
      for (size_t i = 0; state && i < state->payload.names.size(); ++i)
        json += (i ? ",\"" : "\"") + state->payload.names[i] +
                "\":" + json_number(state->payload.position[i] / kDeg);
      host().report_json("joints_deg", json + "}");
      finish();
    }
  }

  void hold(double t) {
    if (t < kSettle) return;
    std::vector<double> now = all_motor_positions();
    if (reference_.empty()) reference_ = now;
    drift_.resize(now.size(), 0.0);
    for (size_t i = 0; i < now.size(); ++i) {
      const double drift = std::abs(now[i] - reference_[i]);
      drift_[i] = std::max(drift_[i], drift);
      if (drift > max_drift_) max_drift_ = drift, worst_ = motor_name(i);
    }
    if (t >= kSettle + hold_time_) {
      host().report("max_drift_deg", max_drift_);
      host().report_json("worst_motor", "\"" + worst_ + "\"");
      std::string json = "{";  // the motors that drifted more than a tenth of a degree
      for (size_t i = 0; i < drift_.size(); ++i)
        if (drift_[i] > 0.1)
          json += (json.size() > 1 ? ",\"" : "\"") + motor_name(i) + "\":" + json_number(drift_[i]);
      host().report_json("drift_deg", json + "}");
      finish();
    }
  }

  void inertial(double t) {
    if (t < kSettle + 1) return;
    if (auto m = inertial_.latest())
      for (size_t i = 0; i < 12 && i < m->payload.values.size(); ++i)
        sum_[i] += m->payload.values[i];
    ++samples_;
    if (t >= kSettle + 1.5) {
      std::string json = "[";
      for (size_t i = 0; i < 12; ++i) json += (i ? "," : "") + json_number(sum_[i] / samples_);
      host().report_json("inertial_mean", json + "]");
      finish();
    }
  }

  void touch(double t) {
    if (t >= 2.5 && phase_ == 0) {  // home reached: nothing may touch yet
      record_skin("before");
      if (t >= kSettle) {
        command_part("torso", {{"torso_pitch", 25}}, 8.0);
        phase_ = 1;
      }
    }
    if (phase_ == 1 && t >= kSettle + 4) {
      record_skin("after");
      report_skin();
      finish();
    }
  }

  // ------------------------------------------------------------ helpers
  template <typename Target>
  void command_all(Target target) {
    for (Part& part : parts_) {
      cubsim::JointCommand c;
      for (size_t i = 0; i < part.motors.size(); ++i) {
        c.modes.push_back(CUBSIM_JOINT_MODE_POSITION);
        c.values.push_back(target(part, i));
        c.ref_speed.push_back(90.0);
      }
      part.command.publish(c);
    }
  }

  void command_part(const std::string& name, const std::map<std::string, double>& targets,
                    double speed = 60.0) {
    for (Part& part : parts_) {
      if (part.name != name) continue;
      cubsim::JointCommand c;
      for (const auto& [motor, value] : targets) {
        c.names.push_back(motor);
        c.modes.push_back(CUBSIM_JOINT_MODE_POSITION);
        c.values.push_back(value);
        c.ref_speed.push_back(speed);
      }
      part.command.publish(c);
    }
  }

  template <typename Target>
  void report_errors(const std::string& which, Target target) {
    double worst = 0;
    std::string worst_name;
    int within = 0, total = 0;
    std::string misses = "{";
    for (Part& part : parts_) {
      auto state = part.state.latest();
      if (!state) continue;
      for (size_t i = 0; i < part.motors.size(); ++i) {
        const double error = std::abs(state->payload.values[i] - target(part, i));
        ++total;
        if (error <= 1.0)
          ++within;
        else
          misses += (misses.size() > 1 ? ",\"" : "\"") + part.motors[i] +
                    "\":" + json_number(state->payload.values[i]);
        if (error > worst) worst = error, worst_name = part.motors[i];
      }
    }
    host().report("max_error_" + which + "_deg", worst);
    host().report_json("worst_" + which, "\"" + worst_name + "\"");
    host().report("within_1deg_" + which, within);
    host().report("motors", total);
    host().report_json("missed_" + which, misses + "}");
  }

  void check_joint_limits() {
    if (host().sim_time() < kSettle) return;  // joints start at 0, which may be outside limits
    auto state = joints_.latest();
    if (!state) return;
    const cubsim_scene& scene = host().scene();
    for (size_t i = 0; i < state->payload.names.size(); ++i) {
      const int32_t j = host().find_joint("icub/" + state->payload.names[i]);
      if (j < 0 || !scene.joints[j].has_limits) continue;
      const double q = state->payload.position[i];
      const double beyond = std::max(q - scene.joints[j].upper, scene.joints[j].lower - q) / kDeg;
      if (beyond > max_violation_) max_violation_ = beyond, violating_ = state->payload.names[i];
    }
  }

  std::vector<double> all_motor_positions() {
    std::vector<double> out;
    for (Part& part : parts_) {
      auto state = part.state.latest();
      for (size_t i = 0; i < part.motors.size(); ++i)
        out.push_back(state ? state->payload.values[i] : 0);
    }
    return out;
  }
  std::string motor_name(size_t k) const {
    for (const Part& part : parts_) {
      if (k < part.motors.size()) return part.motors[k];
      k -= part.motors.size();
    }
    return "";
  }

  void record_skin(const std::string& when) {
    for (auto* port : {&skin_left_, &skin_right_}) {
      auto m = port->latest();
      if (!m) continue;
      const size_t n = m->payload.values.size() / 2;
      for (size_t i = 0; i < n; ++i) {
        const std::string key =
            when + "." + m->payload.names[i].substr(0, m->payload.names[i].size() - 3);
        skin_[key] = std::max(skin_[key], m->payload.values[i]);
        force_[key] = std::max(force_[key], m->payload.values[n + i]);
      }
    }
  }
  void report_skin() {
    std::string on = "{", force = "{";
    for (const auto& [key, value] : skin_) {
      on += (on.size() > 1 ? ",\"" : "\"") + key + "\":" + json_number(value);
      force += (force.size() > 1 ? ",\"" : "\"") + key + "\":" + json_number(force_[key]);
    }
    host().report_json("skin_on", on + "}");
    host().report_json("skin_force_n", force + "}");
  }

  void finish() {
    host().report("max_limit_violation_deg", max_violation_);
    host().report_json("violating_joint", "\"" + violating_ + "\"");
    host().request_stop(false, "icub_probe: scenario " + scenario_ + " done");
    phase_ = 99;
  }

  std::string scenario_;
  std::vector<Part> parts_;
  cubsim::Input<cubsim::JointState> joints_;
  cubsim::Input<cubsim::Vector> skin_left_, skin_right_, inertial_;
  int phase_ = 0;
  double max_violation_ = -1e9;
  std::string violating_;
  std::vector<double> reference_;
  double max_drift_ = 0;
  std::string worst_;
  std::vector<double> drift_;
  double hold_time_ = 60;
  std::array<double, 12> sum_{};
  int samples_ = 0;
  std::map<std::string, double> skin_, force_;
};

}  // namespace

CUBSIM_PLUGIN(IcubProbe, "icub_probe", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "test driver for icub_control: commands parts and reports what the robot did")
