// pick_and_place: the dynamic analysis of the thesis's section 5.1.4.
//
// Drives the iCub's torso and both arms through a keyframed routine (approach a cube, hold it
// between the palms, lift it, carry it, put it down, let go, return) with linear joint motions
// sampled every plugin step (10 ms at rate 100), through icub_control's part ports. Records
// the actuating torques the physics backend reports on /<robot>/state for trunk pitch, yaw and
// roll and one arm's shoulder pitch and yaw, elbow, forearm roll (wrist pronosupination) and
// wrist pitch; follows the cube on /physics/poses. At the end writes torques.csv,
// torques_trunk_arm.png (like Figure 25) and torques_wrist.png (like Figure 26) into the
// output folder and reports peak_torque_nm (joint -> peak |torque|) and object_lifted.
#include <array>
#include <cmath>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "contact_log.hpp"
#include "keyframes.hpp"
#include "torque_plot.hpp"

namespace pick_and_place {

namespace {

struct Recorded {
  std::string key;    // metric key, the thesis's name
  std::string title;  // plot title
  std::string joint;  // URDF joint (side prefix added for the arm)
  bool arm;
};

const std::vector<Recorded>& recorded_joints() {
  static const std::vector<Recorded> joints = {
      {"trunk_pitch", "(a) pitch of trunk", "torso_pitch", false},
      {"trunk_yaw", "(b) yaw of trunk", "torso_yaw", false},
      {"trunk_roll", "(c) roll of trunk", "torso_roll", false},
      {"shoulder_pitch", "(d) pitch of shoulder", "shoulder_pitch", true},
      {"shoulder_yaw", "(e) yaw of shoulder", "shoulder_yaw", true},
      {"elbow", "(f) pitch of elbow", "elbow", true},
      {"forearm_roll", "(a) roll of forearm", "wrist_prosup", true},
      {"wrist_pitch", "(b) pitch of wrist", "wrist_pitch", true},
  };
  return joints;
}

const char* kArmNames[kArmMotors] = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                                     "wrist_prosup",   "wrist_pitch",   "wrist_yaw"};

std::string number(double v) {
  std::ostringstream out;
  out.precision(8);
  out << v;
  return out.str();
}

}  // namespace

class PickAndPlace : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    robot_ = param<std::string>("robot", "icub");
    object_ = param<std::string>("object", "cube");
    const std::string table = param<std::string>("table", "table");
    contact_log_.emplace(robot_,
                         std::map<std::string, std::string>{{"cube", object_}, {"table", table}});
    const std::string side = param<std::string>("arm", "left");
    if (side != "left" && side != "right")
      throw std::runtime_error("pick_and_place: arm must be 'left' or 'right', not '" + side + "'");
    prefix_ = side == "left" ? "l_" : "r_";
    settle_ = param<double>("settle", 0.5);
    lift_threshold_ = param<double>("lift_threshold", 0.02);
    placed_tolerance_ = param<double>("placed_tolerance", 0.02);

    std::vector<Keyframe> keys;
    for (int k = 0;; ++k) {
      const std::string name = "key_" + std::to_string(k);
      const std::string text = param<std::string>(name.c_str(), "");
      if (text.empty()) break;
      try {
        keys.push_back(parse_keyframe(text));
      } catch (const std::exception& e) {
        throw std::runtime_error("pick_and_place: parameter '" + name + "': " + e.what());
      }
    }
    try {
      schedule_.emplace(std::move(keys));
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("pick_and_place: ") + e.what() +
                               " (give them as parameters key_0, key_1, ...)");
    }

    torso_ = output<cubsim::JointCommand>("/" + robot_ + "/torso/command");
    left_arm_ = output<cubsim::JointCommand>("/" + robot_ + "/left_arm/command");
    right_arm_ = output<cubsim::JointCommand>("/" + robot_ + "/right_arm/command");
    joints_ = input<cubsim::JointState>("/" + robot_ + "/state");
    poses_ = input<cubsim::Poses>("/physics/poses");
    contacts_ = input<cubsim::Contacts>("/physics/contacts");
    series_.assign(recorded_joints().size(), {});
  }

  void step(double t, double dt) override {
    const double start = schedule_->keys().front().time;
    if (t + 1e-9 >= start && t < schedule_->end_time() + dt) command(t, dt);
    if (t + 1e-9 >= start) record(t - start);
    if (auto contacts = contacts_.latest()) contact_log_->add(contacts->payload, t, dt);
    if (t >= schedule_->end_time() + settle_ && !finished_) {
      finished_ = true;
      host().request_stop(false, "pick_and_place: routine done");
    }
  }

  void stop() override { write_results(); }

 private:
  // Sends the routine's targets for the end of this step; the mean speed makes each move last
  // one step, so the references follow the straight line between keyframes sample by sample.
  void command(double t, double dt) {
    const Keyframe now = last_sent_ ? *last_sent_ : schedule_->at(t);
    const Keyframe next = schedule_->at(t + dt);
    cubsim::JointCommand torso;
    const char* torso_names[3] = {"torso_pitch", "torso_roll", "torso_yaw"};
    for (int i = 0; i < 3; ++i) add(torso, torso_names[i], now.torso[i], next.torso[i], dt);
    torso_.publish(torso);
    for (const char* side : {"l_", "r_"}) {
      cubsim::JointCommand arm;
      for (int i = 0; i < kArmMotors; ++i)
        add(arm, std::string(side) + kArmNames[i], now.arm[i], next.arm[i], dt);
      (side[0] == 'l' ? left_arm_ : right_arm_).publish(arm);
    }
    last_sent_ = next;
  }

  static void add(cubsim::JointCommand& c, const std::string& motor, double from, double to,
                  double dt) {
    c.names.push_back(motor);
    c.modes.push_back(CUBSIM_JOINT_MODE_POSITION);
    c.values.push_back(to);
    c.ref_speed.push_back(std::max(std::abs(to - from) / dt, 1e-3));
  }

  void record(double time) {
    auto state = joints_.latest();
    if (!state) return;
    const cubsim::JointState& s = state->payload;
    if (slots_.empty()) {
      for (const Recorded& r : recorded_joints()) {
        const std::string name = r.arm ? prefix_ + r.joint : r.joint;
        int slot = -1;
        for (size_t i = 0; i < s.names.size(); ++i)
          if (s.names[i] == name) slot = static_cast<int>(i);
        if (slot < 0)
          throw std::runtime_error("pick_and_place: /" + robot_ + "/state has no joint '" + name +
                                   "'");
        slots_.push_back(slot);
      }
    }
    time_.push_back(time);
    for (size_t k = 0; k < slots_.size(); ++k)
      series_[k].push_back(static_cast<size_t>(slots_[k]) < s.effort.size() ? s.effort[slots_[k]]
                                                                            : 0.0);
    if (auto poses = poses_.latest()) {
      const cubsim::Poses& p = poses->payload;
      if (object_slot_ < 0)
        for (size_t i = 0; i < p.names.size(); ++i)
          if (p.names[i] == object_) object_slot_ = static_cast<int>(i);
      if (object_slot_ < 0)
        throw std::runtime_error("pick_and_place: /physics/poses has no body '" + object_ +
                                 "' (set the parameter 'object' to the cube's name)");
      const double z = p.poses[7 * static_cast<size_t>(object_slot_) + 2];
      const double x = p.poses[7 * static_cast<size_t>(object_slot_)];
      const double y = p.poses[7 * static_cast<size_t>(object_slot_) + 1];
      if (object_z_.empty()) start_xyz_ = {x, y, z};
      object_z_.push_back(z);
      final_xyz_ = {x, y, z};
      note_key_posture(p, time);
    }
  }

  // At each keyframe time: where the palms and the cube are (the geometry's ground truth).
  void note_key_posture(const cubsim::Poses& p, double time) {
    const auto& keys = schedule_->keys();
    const double start = keys.front().time;
    while (next_key_ < keys.size() && time + start + 1e-9 >= keys[next_key_].time) {
      std::ostringstream out;
      out.precision(4);
      out << (key_postures_.empty() ? "" : ",") << "{\"time_s\":" << keys[next_key_].time - start
          << ",\"phase\":\"" << keys[next_key_].phase << "\"";
      for (const std::string& body : {robot_ + "/l_hand", robot_ + "/r_hand", object_})
        for (size_t i = 0; i < p.names.size(); ++i)
          if (p.names[i] == body)
            out << ",\"" << body << "\":[" << p.poses[7 * i] << "," << p.poses[7 * i + 1] << ","
                << p.poses[7 * i + 2] << "]";
      if (object_slot_ >= 0) {  // how far the cube's up axis leans from the vertical
        const double* q = &p.poses[7 * static_cast<size_t>(object_slot_) + 3];
        const double lean = 2 * std::asin(std::min(1.0, std::hypot(q[1], q[2])));
        out << ",\"" << object_ << "_tilt_deg\":" << lean * 180 / M_PI;
      }
      key_postures_ += out.str() + "}";
      ++next_key_;
    }
  }

  void write_results() {
    if (time_.empty()) return;
    const std::filesystem::path dir = host().output_dir();
    std::filesystem::create_directories(dir);
    {
      std::ofstream csv(dir / "torques.csv");
      csv << "time_s";
      for (size_t k = 0; k < slots_.size(); ++k) csv << "," << recorded_joints()[k].key << "_nm";
      csv << ",object_z_m\n";
      for (size_t i = 0; i < time_.size(); ++i) {
        csv << number(time_[i]);
        for (const auto& s : series_) csv << "," << number(s[i]);
        csv << "," << (i < object_z_.size() ? number(object_z_[i]) : "");
        csv << "\n";
      }
    }
    std::vector<Panel> trunk_arm, wrist;
    for (size_t k = 0; k < series_.size(); ++k)
      (k < 6 ? trunk_arm : wrist).push_back({recorded_joints()[k].title, series_[k]});
    write_torque_plot(dir / "torques_trunk_arm.png", time_, trunk_arm, 2);
    write_torque_plot(dir / "torques_wrist.png", time_, wrist, 1);

    std::string peaks = "{", times = "{";
    double largest = 0;
    std::string largest_key;
    for (size_t k = 0; k < series_.size(); ++k) {
      double peak = 0, when = 0;
      for (size_t i = 0; i < series_[k].size(); ++i)
        if (std::abs(series_[k][i]) > peak) peak = std::abs(series_[k][i]), when = time_[i];
      const std::string& key = recorded_joints()[k].key;
      peaks += (k ? ",\"" : "\"") + key + "\":" + number(peak);
      times += (k ? ",\"" : "\"") + key + "\":" + number(when);
      if (peak > largest) largest = peak, largest_key = key;
    }
    host().report_json("peak_torque_nm", peaks + "}");
    host().report_json("peak_time_s", times + "}");
    host().report_json("largest_torque_joint", "\"" + largest_key + "\"");

    double top = -1e9;
    for (double z : object_z_) top = std::max(top, z);
    const double rise = object_z_.empty() ? 0 : top - start_xyz_[2];
    const double moved = std::hypot(final_xyz_[0] - start_xyz_[0], final_xyz_[1] - start_xyz_[1]);
    const bool put_down = std::abs(final_xyz_[2] - start_xyz_[2]) < placed_tolerance_;
    host().report("object_max_rise_m", rise);
    host().report("object_final_height_change_m", final_xyz_[2] - start_xyz_[2]);
    host().report("object_displacement_m", moved);
    host().report_json("object_lifted", rise > lift_threshold_ && put_down ? "true" : "false");
    host().report("duration_s", time_.back());
    host().report_json("robot_contacts", contact_log_->json());
    host().report_json("key_postures", "[" + key_postures_ + "]");
  }

  std::string robot_, object_, prefix_;
  double settle_ = 0.5, lift_threshold_ = 0.02, placed_tolerance_ = 0.02;
  std::optional<Schedule> schedule_;
  std::optional<Keyframe> last_sent_;
  cubsim::Output<cubsim::JointCommand> torso_, left_arm_, right_arm_;
  cubsim::Input<cubsim::JointState> joints_;
  cubsim::Input<cubsim::Poses> poses_;
  cubsim::Input<cubsim::Contacts> contacts_;
  std::optional<ContactLog> contact_log_;
  std::vector<int> slots_;
  std::vector<double> time_;
  std::vector<std::vector<double>> series_;
  std::vector<double> object_z_;
  std::array<double, 3> start_xyz_{}, final_xyz_{};
  int object_slot_ = -1;
  size_t next_key_ = 0;
  std::string key_postures_;
  bool finished_ = false;
};

}  // namespace pick_and_place

CUBSIM_PLUGIN(pick_and_place::PickAndPlace, "pick_and_place", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "pick-and-place dynamic analysis: keyframed linear joint motions, actuating torques "
              "as CSV and plots, peak torques and whether the cube was lifted")
