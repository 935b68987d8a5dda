// icub_control: the iCub's control boards over the physics backend's joint ports.
//
// Reads the scene's part map for its robot and, per part, takes position (minimum-jerk, with a
// reference speed), velocity and torque commands in degrees on /<robot>/<part>/command and
// publishes /<robot>/<part>/state. Turns motor goals into URDF joint commands on
// /<robot>/command (a joint driven by several motors gets the sum of gain x motor position),
// reads /<robot>/state and /<robot>/touch, and publishes the hands' skin and the head's
// inertial sensor. Holds the home posture (home_<part> parameters, degrees) from the start.
#include <cubsim/plugin.hpp>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hand_skin.hpp"
#include "inertial_sensor.hpp"
#include "motor_map.hpp"
#include "part_controller.hpp"

namespace icub {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// The iCub's usual home posture, degrees, per part in the part's motor order.
const std::map<std::string, std::vector<double>>& default_home() {
  static const std::map<std::string, std::vector<double>> home = {
      {"head", {0, 0, 0, 0, 0, 0}},
      {"torso", {0, 0, 0}},
      {"left_arm", {-30, 30, 0, 45, 0, 0, 0, 0, 10, 0, 0, 0, 0, 0, 0, 0}},
      {"right_arm", {-30, 30, 0, 45, 0, 0, 0, 0, 10, 0, 0, 0, 0, 0, 0, 0}},
      {"left_leg", {0, 0, 0, 0, 0, 0}},
      {"right_leg", {0, 0, 0, 0, 0, 0}},
  };
  return home;
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::string hand_of(const std::string& sensor) {
  if (sensor.starts_with("left_")) return "left_hand";
  if (sensor.starts_with("right_")) return "right_hand";
  return {};
}
}  // namespace

class IcubControl : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    settings_.ref_speed_deg = param<double>("ref_speed", settings_.ref_speed_deg);
    settings_.done_tolerance_deg = param<double>("done_tolerance", settings_.done_tolerance_deg);
    home_time_ = param<double>("home_time", 2.0);
    const double touch_threshold = param<double>("touch_threshold", 0.05);
    if (!(settings_.ref_speed_deg > 0) || !(home_time_ >= 0) || !(touch_threshold >= 0))
      throw std::runtime_error(
          "icub_control: ref_speed must be > 0 deg/s, home_time >= 0 s, touch_threshold >= 0 N");

    const std::vector<std::string> clients = split_words(param<std::string>("command_clients", ""));
    const cubsim_scene& scene = host().scene();
    map_ = std::make_unique<MotorMap>(scene, robot_);
    for (const PartInfo& part : map_->parts()) {
      parts_.emplace_back(*this, robot_, part, *map_, settings_, clients);
      home_.push_back(read_home(part));
    }
    joint_state_ = input<cubsim::JointState>("/" + robot_ + "/state");
    touch_ = input<cubsim::Vector>("/" + robot_ + "/touch");
    joint_command_ = output<cubsim::JointCommand>("/" + robot_ + "/command");
    open_sensors(scene, touch_threshold);
    prepare_joint_command();
  }

  void start() override {
    const cubsim_scene& scene = host().scene();
    Eigen::VectorXd q(static_cast<Eigen::Index>(map_->joints().size()));
    for (size_t j = 0; j < map_->joints().size(); ++j)
      q[static_cast<Eigen::Index>(j)] =
          scene.joints[map_->joints()[j].scene_index].initial_position;
    measured_q_ = q;
    measured_qdot_ = measured_tau_ = Eigen::VectorXd::Zero(q.size());
    const Eigen::VectorXd m = map_->motors_from_joints(q);
    goals_.assign(map_->motors().size(), MotorGoal{});
    const double t = host().sim_time();
    for (size_t p = 0; p < parts_.size(); ++p)
      for (size_t i = 0; i < parts_[p].part().motors.size(); ++i) {
        const size_t motor = parts_[p].part().motors[i];
        const double from = m[static_cast<Eigen::Index>(motor)];
        MotorGoal& goal = goals_[motor];
        goal.reference = from;
        const double target = std::clamp(home_[p][i] * kDeg, map_->motors()[motor].lower,
                                         map_->motors()[motor].upper);
        goal.trajectory = MinimumJerk(from, target, t, home_time_);
      }
    last_time_ = t;
  }

  void step(double t, double dt) override {
    read_joint_state();
    const Eigen::VectorXd m = map_->motors_from_joints(measured_q_);
    for (PartController& part : parts_) part.take_command(goals_, m, t);
    for (size_t k = 0; k < goals_.size(); ++k) {
      const MotorInfo& info = map_->motors()[k];
      goals_[k].advance(t, dt, info.lower, info.upper, m[static_cast<Eigen::Index>(k)]);
    }
    send_joint_command(m);
    const Eigen::VectorXd mdot = map_->motors_from_joints(measured_qdot_);
    const Eigen::VectorXd tau = map_->motor_torques(measured_tau_);
    for (PartController& part : parts_) part.publish(goals_, m, mdot, tau, t);
    publish_sensors(t);
  }

  std::vector<uint8_t> save_state() override {
    cubsim::StateWriter out("icub_control", 1);
    out.put(static_cast<uint64_t>(goals_.size()));
    for (const MotorGoal& g : goals_) {
      out.put(g.mode);
      out.put(g.trajectory.from());
      out.put(g.trajectory.target());
      out.put(g.trajectory.start_time());
      out.put(g.trajectory.duration());
      out.put(g.reference);
      out.put(g.speed);
      out.put(g.torque);
    }
    return out.bytes();
  }

  void load_state(const std::vector<uint8_t>& bytes) override {
    cubsim::StateReader in(bytes, "icub_control", 1, 1);
    if (in.get<uint64_t>() != goals_.size())
      throw std::runtime_error("icub_control: the saved state is for another number of motors");
    for (MotorGoal& g : goals_) {
      g.mode = in.get<int32_t>();
      const double from = in.get<double>(), to = in.get<double>();
      const double start = in.get<double>(), duration = in.get<double>();
      g.trajectory = MinimumJerk(from, to, start, duration);
      g.reference = in.get<double>();
      g.speed = in.get<double>();
      g.torque = in.get<double>();
    }
  }

 private:
  std::vector<double> read_home(const PartInfo& part) {
    const auto found = default_home().find(part.name);
    std::vector<double> fallback = found != default_home().end()
                                       ? found->second
                                       : std::vector<double>(part.motors.size(), 0.0);
    const std::string name = "home_" + part.name;
    std::vector<double> home = param<std::vector<double>>(name.c_str(), fallback);
    if (home.size() != part.motors.size())
      throw std::runtime_error("icub_control: parameter '" + name + "' has " +
                               std::to_string(home.size()) + " values; the " + part.name + " has " +
                               std::to_string(part.motors.size()) +
                               " motors (give one angle in degrees per motor)");
    return home;
  }

  void open_sensors(const cubsim_scene& scene, double touch_threshold) {
    std::map<std::string, std::vector<std::string>> hands;
    for (uint32_t i = 0; i < scene.sensor_count; ++i) {
      const cubsim_sensor& s = scene.sensors[i];
      if (robot_ != s.model) continue;
      const std::string type = s.type;
      if (type == "touch" && !hand_of(s.name).empty()) hands[hand_of(s.name)].push_back(s.name);
      if (type == "imu" && !imu_) {
        cubsim::Pose mount;
        std::copy(s.pose, s.pose + CUBSIM_POSE_SIZE, mount.begin());
        imu_.emplace(host(), s.body, mount,
                     Eigen::Vector3d(scene.gravity[0], scene.gravity[1], scene.gravity[2]));
      }
    }
    for (auto& [hand, sensors] : hands)
      skins_.emplace_back(*this, "/" + robot_ + "/skin/" + hand, sensors, touch_threshold);
    if (imu_) inertial_ = output<cubsim::Vector>("/" + robot_ + "/inertial");
  }

  void prepare_joint_command() {
    for (const DrivenJoint& j : map_->joints()) command_.names.push_back(j.urdf_name);
    command_.modes.assign(map_->joints().size(), CUBSIM_JOINT_MODE_POSITION);
    command_.values.assign(map_->joints().size(), 0.0);
  }

  void read_joint_state() {
    auto received = joint_state_.latest();
    if (!received) return;
    const cubsim::JointState& s = received->payload;
    if (state_slots_.size() != s.names.size()) {
      state_slots_.assign(s.names.size(), -1);
      for (size_t i = 0; i < s.names.size(); ++i)
        for (size_t j = 0; j < map_->joints().size(); ++j)
          if (map_->joints()[j].urdf_name == s.names[i]) state_slots_[i] = static_cast<int>(j);
    }
    for (size_t i = 0; i < s.names.size(); ++i) {
      if (state_slots_[i] < 0) continue;
      const Eigen::Index j = state_slots_[i];
      if (i < s.position.size()) measured_q_[j] = s.position[i];
      if (i < s.velocity.size()) measured_qdot_[j] = s.velocity[i];
      if (i < s.effort.size()) measured_tau_[j] = s.effort[i];
    }
  }

  // A joint follows the sum of its motors' references; it is in torque mode only when every
  // motor driving it is in torque (or idle) mode, and idle only when all are idle.
  void send_joint_command(const Eigen::VectorXd& measured_motors) {
    for (size_t j = 0; j < map_->joints().size(); ++j) {
      double position = 0, torque = 0;
      bool any_position = false, any_torque = false;
      for (size_t m : map_->motors_of_joint(j)) {
        const MotorGoal& goal = goals_[m];
        const double gain = gain_of(m, j);
        any_position |= goal.drives_position();
        any_torque |= goal.mode == CUBSIM_JOINT_MODE_TORQUE;
        position += gain * (goal.drives_position() ? goal.reference
                                                   : measured_motors[static_cast<Eigen::Index>(m)]);
        if (goal.mode == CUBSIM_JOINT_MODE_TORQUE) torque += gain * goal.torque;
      }
      const DrivenJoint& joint = map_->joints()[j];
      if (any_position) {
        command_.modes[j] = CUBSIM_JOINT_MODE_POSITION;
        command_.values[j] = std::clamp(position, joint.lower, joint.upper);
      } else if (any_torque) {
        command_.modes[j] = CUBSIM_JOINT_MODE_TORQUE;
        command_.values[j] = torque;
      } else {
        command_.modes[j] = CUBSIM_JOINT_MODE_IDLE;
        command_.values[j] = 0;
      }
    }
    joint_command_.publish(command_);
  }

  double gain_of(size_t motor, size_t joint) const {
    double gain = 0;
    for (const Drive& d : map_->motors()[motor].drives)
      if (d.joint == joint) gain += d.gain;
    return gain;
  }

  void publish_sensors(double t) {
    if (auto touch = touch_.latest())
      for (HandSkin& skin : skins_) skin.publish(touch->payload);
    if (imu_) {
      const std::array<double, 12> values = imu_->update(t - last_time_);
      cubsim::Vector message;
      message.values.assign(values.begin(), values.end());
      message.names = {"roll",    "pitch",   "yaw",     "acc_x", "acc_y", "acc_z",
                       "omega_x", "omega_y", "omega_z", "mag_x", "mag_y", "mag_z"};
      inertial_.publish(message);
    }
    last_time_ = t;
  }

  std::string robot_;
  ControlSettings settings_;
  double home_time_ = 2.0;
  std::unique_ptr<MotorMap> map_;
  std::vector<PartController> parts_;
  std::vector<std::vector<double>> home_;
  std::vector<MotorGoal> goals_;
  Eigen::VectorXd measured_q_, measured_qdot_, measured_tau_;
  std::vector<int> state_slots_;
  cubsim::Input<cubsim::JointState> joint_state_;
  cubsim::Input<cubsim::Vector> touch_;
  cubsim::Output<cubsim::JointCommand> joint_command_;
  cubsim::JointCommand command_;
  std::vector<HandSkin> skins_;
  std::optional<InertialSensor> imu_;
  cubsim::Output<cubsim::Vector> inertial_;
  double last_time_ = 0;
};

}  // namespace icub

CUBSIM_PLUGIN(icub::IcubControl, "icub_control", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "iCub control boards: per-part minimum-jerk position, velocity and torque control, "
              "hand skin and head inertial ports")
