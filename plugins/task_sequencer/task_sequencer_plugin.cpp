// task_sequencer: the enactive experiment's behaviour. Reads what the robot hears, sees and
// feels, runs the TaskSequence state machine, and drives vision's attention, reaching and
// grasping. Logs every phase with its sim time and reports the phase list and the outcome.
#include <cubsim/plugin.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "enactive/heard_word.hpp"
#include "task_sequence.hpp"

namespace {

using cubsim::Text;
using cubsim::Vector;
using namespace task_sequencer;

// A named value of a Vector message, or `fallback` when it has no such name.
double field(const Vector& v, const std::string& name, double fallback = 0) {
  for (size_t i = 0; i < v.names.size() && i < v.values.size(); ++i)
    if (v.names[i] == name) return v.values[i];
  return fallback;
}

Position position_param(const std::vector<double>& v, const std::string& name) {
  if (v.size() != 3)
    throw std::runtime_error("task_sequencer: parameter '" + name +
                             "' needs three numbers x y z (m, robot root frame)");
  return {v[0], v[1], v[2]};
}

// "p r y t v g; p r y t v g; ...": head postures in degrees, six numbers each.
std::vector<HeadPosture> postures_param(const std::string& text) {
  std::vector<HeadPosture> out;
  std::istringstream groups(text);
  std::string group;
  while (std::getline(groups, group, ';')) {
    if (group.find_first_not_of(' ') == std::string::npos) continue;
    std::istringstream numbers(group);
    HeadPosture p{};
    for (double& v : p)
      if (!(numbers >> v))
        throw std::runtime_error("task_sequencer: search_postures '" + group +
                                 "' is not six numbers (neck pitch, roll, yaw, eyes tilt, "
                                 "version, vergence, deg); separate postures by ';'");
    std::string extra;
    if (numbers >> extra)
      throw std::runtime_error("task_sequencer: search_postures '" + group +
                               "' has more than six numbers; separate postures by ';'");
    out.push_back(p);
  }
  return out;
}

std::string postures_text(const std::vector<HeadPosture>& postures) {
  std::ostringstream text;
  for (const HeadPosture& p : postures) {
    if (text.tellp() > 0) text << "; ";
    for (size_t i = 0; i < p.size(); ++i) text << (i ? " " : "") << p[i];
  }
  return text.str();
}

class TaskSequencerPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    SequencerSettings s;
    s.colours = param<std::vector<std::string>>("colours", s.colours);
    s.basket_colour = param<std::string>("basket_colour", s.basket_colour);
    if (std::find(s.colours.begin(), s.colours.end(), s.basket_colour) == s.colours.end())
      throw std::runtime_error("task_sequencer: basket_colour '" + s.basket_colour +
                               "' is not one of the colours (give the vision plugin's list)");
    s.fixation_px = param<double>("fixation_px", s.fixation_px);
    s.fixation_s = param<double>("fixation_s", s.fixation_s);
    s.phase_timeout_s = param<double>("phase_timeout", s.phase_timeout_s);
    s.basket_search_s = param<double>("basket_search", s.basket_search_s);
    s.basket_sightings = param<int>("basket_sightings", s.basket_sightings);
    if (s.basket_sightings < 0 || s.basket_sightings > 400)
      throw std::runtime_error(
          "task_sequencer: basket_sightings must be 0 (always look for the basket first) to 400 "
          "(the sightings kept)");
    if (s.fixation_px <= 0 || s.fixation_s < 0 || s.phase_timeout_s <= 0)
      throw std::runtime_error(
          "task_sequencer: fixation_px and phase_timeout must be > 0, fixation_s >= 0");
    const auto offset = [&](const char* name, const Position& fallback) {
      return position_param(param<std::vector<double>>(name, {fallback.begin(), fallback.end()}),
                            name);
    };
    s.object_offset = offset("object_offset", s.object_offset);
    s.ball_offset = offset("ball_offset", s.ball_offset);
    const auto table_top = param<std::vector<double>>("table_top", {});
    if (table_top.size() > 1)
      throw std::runtime_error("task_sequencer: table_top is one number (root frame z, m)");
    if (!table_top.empty()) s.table_top = table_top[0];
    s.lowest_centre = param<double>("lowest_centre", s.lowest_centre);
    s.highest_basket = param<double>("highest_basket", s.highest_basket);
    if (s.lowest_centre < 0 || s.lowest_centre > 0.2 || !(s.highest_basket > 0))
      throw std::runtime_error(
          "task_sequencer: lowest_centre must be 0 to 0.2 m and highest_basket positive");
    s.lift_offset = offset("lift_offset", s.lift_offset);
    s.lift_approach = param<double>("lift_approach", s.lift_approach);
    if (!(s.lift_approach >= 0 && s.lift_approach <= 0.3))
      throw std::runtime_error(
          "task_sequencer: lift_approach must be 0 (straight up) to 0.3 m (reaching's approach "
          "height for the lift)");
    s.basket_offset = offset("basket_offset", s.basket_offset);
    s.grasp_attempts = param<int>("grasp_attempts", s.grasp_attempts);
    s.lift_check_s = param<double>("lift_check", s.lift_check_s);
    s.left_behind_m = param<double>("left_behind", s.left_behind_m);
    if (s.lift_check_s < 0 || s.left_behind_m < 0)
      throw std::runtime_error("task_sequencer: lift_check and left_behind must be >= 0");
    if (s.grasp_attempts < 1)
      throw std::runtime_error("task_sequencer: grasp_attempts must be at least 1");
    s.search_after_s = param<double>("search_after", s.search_after_s);
    s.search_hold_s = param<double>("search_hold", s.search_hold_s);
    if (s.search_after_s < 0 || s.search_hold_s <= 0)
      throw std::runtime_error("task_sequencer: search_after must be >= 0 and search_hold > 0 (s)");
    s.search_postures =
        postures_param(param<std::string>("search_postures", postures_text(s.search_postures)));
    sequence_.emplace(s);

    word_ = input<Text>("/speech/word");
    objects_ = input<Vector>("/vision/objects");
    gaze_ = input<Vector>("/vision/gaze");
    goal_ = input<Vector>("/goal_selection/goal");
    reaching_ = input<Vector>("/reaching/status");
    grasping_ = input<Vector>("/grasping/status");
    attend_ = output<Text>("/vision/attend");
    target_ = output<Vector>("/reaching/target");
    grasp_ = output<Text>("/grasping/command");
    phase_port_ = output<Text>("/task_sequencer/phase");
    reset_ = input<Text>("/task_sequencer/reset");
  }

  void start() override {
    attend_.publish({"none"});  // nothing is looked at before a command
    publish_phase();
  }

  void step(double sim_time, double) override {
    const Perception in = perceive(sim_time);
    const size_t logged = sequence_->phases().size();
    const Actions out = sequence_->update(in);
    if (out.attend) {
      attend_.publish({*out.attend});
      if (out.attend->starts_with("look "))
        host().info("task_sequencer: t=" + seconds(sim_time) + " s the " +
                    sequence_->command()->object.text() + " is not in view: search, " +
                    *out.attend);
    }
    if (out.grasp) grasp_.publish({*out.grasp});
    if (out.reach_target) {
      Vector target;  // no values: home
      if (*out.reach_target != Position{0, 0, 0}) {
        target.values.assign(out.reach_target->begin(), out.reach_target->end());
        target.names = {"x", "y", "z"};
        if (out.approach)
          target.values.push_back(*out.approach), target.names.push_back("approach");
      }
      target_.publish(target);
    }
    if (sequence_->phases().size() != logged) announce(logged);
  }

  void stop() override {
    nlohmann::json phases = nlohmann::json::array();
    for (const PhaseEntry& p : sequence_->phases())
      phases.push_back({{"name", p.name}, {"t", p.time}});
    host().report_json("phases", phases.dump());
    host().report_json("outcome", nlohmann::json(outcome()).dump());
    host().report_json("command", nlohmann::json(command_text()).dump());
    host().report_json("goal", nlohmann::json(goal_text()).dump());
    host().report("commands_heard", static_cast<double>(sequence_->commands_heard()));
    host().report("search_steps", static_cast<double>(sequence_->search_steps()));
    host().report("grasp_attempts", static_cast<double>(sequence_->attempt()));
    if (!sequence_->failure().empty())
      host().report_json("failure", nlohmann::json(sequence_->failure()).dump());
  }

 private:
  Perception perceive(double time) {
    Perception in;
    in.time = time;
    in.reset = reset_.take_new().has_value();
    if (auto m = word_.take_new()) {
      const auto heard = cubsim::enactive::parse_heard_word(m->payload.text);
      if (!heard.word.empty()) {
        in.heard = heard.word;
        host().info("task_sequencer: t=" + seconds(time) + " s heard \"" + heard.word + "\"");
      }
    }
    if (auto m = objects_.take_new())
      in.objects = cubsim::enactive::parse_seen_objects(m->payload.values);
    if (auto m = gaze_.take_new())
      in.gaze = Gaze{field(m->payload, "tracking") > 0.5, field(m->payload, "error_x_px"),
                     field(m->payload, "error_y_px")};
    if (auto m = goal_.take_new())
      in.goal = GoalDecision{static_cast<Goal>(static_cast<int>(field(m->payload, "goal"))),
                             static_cast<long>(field(m->payload, "command"))};
    if (auto m = reaching_.take_new())
      in.reaching = ReachingStatus{field(m->payload, "moving") > 0.5,
                                   field(m->payload, "done") > 0.5,
                                   {field(m->payload, "target_x"), field(m->payload, "target_y"),
                                    field(m->payload, "target_z")},
                                   m->stamp};
    if (auto m = grasping_.take_new())
      in.grasping = GraspingStatus{static_cast<int>(field(m->payload, "state")),
                                   field(m->payload, "done") > 0.5,
                                   field(m->payload, "holding") > 0.5, m->stamp};
    return in;
  }

  void announce(size_t from) {
    const auto& phases = sequence_->phases();
    for (size_t i = from; i < phases.size(); ++i) {
      std::string line = "task_sequencer: t=" + seconds(phases[i].time) + " s " + phases[i].name;
      if (phases[i].name == "attend" && sequence_->command())
        line += " the " + sequence_->command()->object.text() + " (\"" + command_text() + "\")";
      if (phases[i].name == "reach" || phases[i].name == "fixate" ||
          phases[i].name == "select_goal")
        line += goal_text().empty() ? "" : " (goal " + goal_text() + ")";
      if (phases[i].name == "reach" || phases[i].name == "lift" || phases[i].name == "reach_basket")
        line += " to " + position_text(sequence_->reach_target());
      if (phases[i].name == "failed") line += ": " + sequence_->failure();
      if (phases[i].name == "retry")
        line +=
            " (" + sequence_->retry_reason() + "): attempt " + std::to_string(sequence_->attempt());
      host().info(line);
    }
    publish_phase();
  }

  void publish_phase() {
    nlohmann::json j{{"phase", phase_name(sequence_->phase())},
                     {"command", command_text()},
                     {"goal", goal_text()},
                     {"commands_heard", sequence_->commands_heard()},
                     {"complete", sequence_->complete()},
                     {"failure", sequence_->failure()}};
    phase_port_.publish({j.dump()});
  }

  std::string outcome() const {
    if (!sequence_->command()) return "no command heard";
    if (sequence_->phase() == Phase::Failed || !sequence_->failure().empty()) return "failed";
    return sequence_->complete() ? "completed" : "unfinished";
  }
  std::string command_text() const {
    return sequence_->command() ? sequence_->command()->text : "";
  }
  std::string goal_text() const {
    return sequence_->goal() ? cubsim::enactive::goal_name(*sequence_->goal()) : "";
  }
  static std::string position_text(const Position& p) {
    char text[64];
    std::snprintf(text, sizeof text, "(%.3f %.3f %.3f) m", p[0], p[1], p[2]);
    return text;
  }
  static std::string seconds(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", t);
    return text;
  }

  std::optional<TaskSequence> sequence_;
  cubsim::Input<Text> word_, reset_;
  cubsim::Input<Vector> objects_, gaze_, goal_, reaching_, grasping_;
  cubsim::Output<Text> attend_, grasp_, phase_port_;
  cubsim::Output<Vector> target_;
};

}  // namespace

CUBSIM_PLUGIN(TaskSequencerPlugin, "task_sequencer", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Turns a heard command and its selected goal into attend, reach, grasp and drop")
