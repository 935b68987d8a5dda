// enactive_eval: the experimenter of the enactive experiment (thesis section 6.5.2). Lays out the
// scene, says a command in a voice (espeak-ng, straight into the robot's audio input), watches
// the task sequencer, and judges from the simulator's truth whether the right thing happened:
// the named object in the basket for "drop", held for "grasp", touched for "reach", fixated for
// its bare name. One episode is the demo (worlds/enactive.world.xml); many, with random layouts,
// commands and held-out voices, are the evaluation (worlds/enactive_eval.world.xml).
#include <chrono>
#include <ctime>
#include <cubsim/plugin.hpp>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "enactive/commands.hpp"
#include "episode_record.hpp"
#include "ground_truth.hpp"
#include "scene_layout.hpp"
#include "spoken_command.hpp"
#include "text_command.hpp"

namespace {

using cubsim::Text;
using namespace enactive_eval;
using cubsim::enactive::Command;
using cubsim::enactive::Goal;

enum class Stage { Layout, Settle, Listen, Verdict, Reset, Finished };

// The task sequencer's latest /task_sequencer/phase.
struct SequencerView {
  std::string phase = "waiting", command, goal, failure;
  long heard = 0;
  bool complete = false;
};

class EnactiveEvalPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    commands_ = split_commands(param<std::string>("command", "drop blue cube into basket"));
    episodes_ = param<int>("episodes", static_cast<int>(commands_.size()));
    if (episodes_ < 1) throw std::runtime_error("enactive_eval: episodes must be at least 1");
    first_episode_ = param<int>("first_episode", 0);
    if (first_episode_ < 0)
      throw std::runtime_error(
          "enactive_eval: first_episode must be 0 or more (the episode of the seed's sequence "
          "to start at)");
    const std::string layout = param<std::string>("layout", "fixed");
    if (layout != "fixed" && layout != "random")
      throw std::runtime_error("enactive_eval: layout '" + layout +
                               "' is neither fixed nor random");
    random_layout_ = layout == "random";
    say_at_ = param<double>("say_at", 2.0);
    speak_ = param<bool>("speak", true);
    voices_ = param<std::vector<std::string>>("voices", {"en-gb-x-gbcwmd+m7-s160-p50"});
    if (voices_.empty()) throw std::runtime_error("enactive_eval: parameter voices names no voice");
    // Bodies are named as the objects, with underscores: "blue cube" is body blue_cube.
    object_bodies_ = param<std::vector<std::string>>(
        "objects", {"blue_ball", "red_ball", "green_ball", "blue_cube", "red_cube", "green_cube",
                    "teddy_bear"});
    for (const std::string& name : object_bodies_) body_index(name);
    for (const Command& c : commands_) named_body(c);
    const std::string basket = param<std::string>("basket", "basket");
    basket_body_ = basket.empty() ? -1 : body_index(basket);
    for (const Command& c : commands_)
      if (c.goal == Goal::Drop && basket_body_ < 0)
        throw std::runtime_error("enactive_eval: '" + c.text +
                                 "' needs a basket (parameter basket)");
    const auto inner = param<std::vector<double>>("basket_inner", {0.14, 0.14});
    if (inner.size() != 2) throw std::runtime_error("enactive_eval: basket_inner needs x y (m)");
    basket_.inner_x = inner[0], basket_.inner_y = inner[1];
    basket_.height = param<double>("basket_height", 0.10);
    const auto region = param<std::vector<double>>("region", {0.20, 0.42, -0.10, 0.12});
    if (region.size() != 4 || region[0] >= region[1] || region[2] >= region[3])
      throw std::runtime_error("enactive_eval: region needs x_min x_max y_min y_max (world, m)");
    region_ = {region[0], region[1], region[2], region[3]};
    const auto reach = param<std::vector<double>>("reach_region", {0.18, 0.24, -0.10, -0.03});
    if (reach.size() != 4 || reach[0] >= reach[1] || reach[2] >= reach[3])
      throw std::runtime_error(
          "enactive_eval: reach_region needs x_min x_max y_min y_max (world, m)");
    reach_region_ = Region{reach[0], reach[1], reach[2], reach[3]};
    reach_clearance_ = param<double>("reach_clearance", 0.12);
    if (reach_clearance_ < 0 || reach_clearance_ > 0.3)
      throw std::runtime_error("enactive_eval: reach_clearance must be 0 to 0.3 m");
    const auto spot = param<std::vector<double>>("reach_spot", {});
    if (!spot.empty() && spot.size() != 2)
      throw std::runtime_error(
          "enactive_eval: reach_spot needs x y (world, m), or no value for the world's places");
    if (spot.size() == 2) reach_spot_ = Spot{spot[0], spot[1]};
    min_distance_ = param<double>("min_distance", 0.07);
    basket_clearance_ = param<double>("basket_clearance", 0.13);
    hand_prefixes_ = param<std::vector<std::string>>(
        "hand_prefixes", {"icub/r_hand", "icub/r_index", "icub/r_middle", "icub/r_ring",
                          "icub/r_little", "icub/r_thumb"});
    episode_timeout_ = param<double>("episode_timeout", 60.0);
    fixation_px_ = param<double>("fixation_px", 20.0);
    settle_s_ = param<double>("settle", 0.6);
    const int sample_rate = param<int>("sample_rate", 8000), block = param<int>("block", 1024);
    const std::string audio_port = param<std::string>("audio_port", "/audio/in");
    if (sample_rate <= 0 || block <= 0)
      throw std::runtime_error("enactive_eval: sample_rate and block must be positive");
    const std::string hear = param<std::string>("hear", "speech");
    if (hear != "speech" && hear != "text")
      throw std::runtime_error("enactive_eval: hear '" + hear +
                               "' is neither speech (say it aloud) nor text (give the word and "
                               "its PB straight to the robot, bypassing speech)");
    if (hear == "text" && speak_) {
      const std::string model = param<std::string>("speech_model", "models/commands.speech-model");
      try {
        command_pbs_ = load_command_pbs(model);
      } catch (const std::exception& e) {
        throw std::runtime_error(std::string("enactive_eval: hear=text needs the speech "
                                             "model's PBs (parameter speech_model): ") +
                                 e.what());
      }
      pb_ = output<cubsim::Vector>("/speech/pb");
      word_ = output<Text>("/speech/word");
    } else if (speak_) {  // otherwise the microphone is the robot's only audio source
      voice_.emplace(sample_rate, block);
      audio_ = output<cubsim::Audio>(audio_port);
    }
    phase_ = input<Text>("/task_sequencer/phase");
    reset_ = output<Text>("/task_sequencer/reset");
    contacts_ = input<cubsim::Contacts>("/physics/contacts");
    left_eye_ = input<cubsim::Image>("/icub/cam/left");
  }

  void start() override {
    wall_start_ = std::chrono::steady_clock::now();
    cpu_start_ = std::clock();
    for (size_t i = 0; i < object_bodies_.size(); ++i)
      rest_poses_.push_back(host().body_pose(body_index(object_bodies_[i])));
    draw_seed_ = host().random_u64();
    episode_ = first_episode_;
  }

  void step(double t, double) override {
    stream_audio(t);
    if (auto m = phase_.take_new()) read_phase(m->payload.text);
    switch (stage_) {
      case Stage::Layout:
        begin_draws();
        next_command_ = draw_command();
        if (random_layout_)
          lay_out(named_body(next_command_));
        else if (reach_spot_)
          hand_over(named_body(next_command_));
        enter(Stage::Settle, t);
        return;
      case Stage::Settle:
        if (!speak_) {
          if (seq_.heard > heard_before_)
            begin_episode(commands_[episode_ % commands_.size()], "microphone", t);
        } else if (t - stage_start_ >= settle_s_ &&
                   t >= (episode_ == first_episode_ ? say_at_ : 0)) {
          if (random_layout_ && displaced() && relayouts_ < 3) {  // knocked while laid out
            ++relayouts_;
            host().warn("enactive_eval: t=" + seconds(t) + " s episode " +
                        std::to_string(episode_) + ": the " + next_command_.object.text() +
                        " moved as the scene settled; laid out again");
            lay_out(named_body(next_command_));
            stage_start_ = t;
            return;
          }
          relayouts_ = 0;
          say_command(t);
        }
        return;
      case Stage::Listen:
        watch_contacts();
        if (!speak_ && seq_.heard > heard_before_ + 1)  // the next scheduled command came first
          judge(t, "not complete when the next command came");
        else if (seq_.heard > heard_before_ && seq_.complete)
          enter(Stage::Verdict, t);
        else if (t - record_.said_at > episode_timeout_)
          judge(t, "timed out in phase " + seq_.phase);
        return;
      case Stage::Verdict:
        watch_contacts();
        if (t - stage_start_ >= 0.5)
          judge(t, seq_.phase == "failed" ? "the sequence failed in " + seq_.failure : "");
        return;
      case Stage::Reset:
        if (t - stage_start_ >= 0.5 && (seq_.phase == "done" || seq_.phase == "waiting" ||
                                        seq_.phase == "failed" || t - stage_start_ > 15))
          next_episode(t);
        return;
      case Stage::Finished:
        return;
    }
  }

  void stop() override {
    if (stage_ == Stage::Listen || stage_ == Stage::Verdict)  // judge what is under way
      record_verdict(host().sim_time(), "not complete when the run ended");
    if (!speak_)  // scheduled commands the robot never took count as failures
      for (int i = static_cast<int>(records_.size()); i < episodes_; ++i) {
        EpisodeRecord missed;
        missed.index = first_episode_ + i;
        missed.command = commands_[static_cast<size_t>(i) % commands_.size()].text;
        missed.voice = "microphone";
        missed.phase = seq_.phase;
        missed.failure = "never heard as a command (or the run ended first)";
        records_.push_back(missed);
      }
    const EvaluationSummary s = summarise(records_);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    host().report("episodes", s.episodes);
    host().report("success_rate", s.success_rate);
    host().report("wrong_object_rate", s.wrong_object_rate);
    host().report("mean_episode_sim_s", s.mean_episode_sim_s);
    host().report("heard_right_rate", s.heard_right_rate);
    host().report("success_rate_when_heard_right", s.success_rate_when_heard_right);
    host().report("goal_selection_accuracy", s.goal_selection_accuracy);
    host().report("real_time_factor", wall > 0 ? host().sim_time() / wall : 0);
    // The process's CPU (every plugin is in it): the factor on one core, whatever the load.
    const double cpu = static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC;
    host().report("real_time_factor_cpu", cpu > 0 ? host().sim_time() / cpu : 0);
    nlohmann::json by_goal = nlohmann::json::object();
    for (const auto& [goal, rate] : s.success_rate_by_goal) by_goal[goal] = rate;
    host().report_json("success_rate_by_goal", by_goal.dump());
    nlohmann::json list = nlohmann::json::array();
    for (const EpisodeRecord& e : records_)
      list.push_back({{"command", e.command},
                      {"heard", e.heard},
                      {"goal", e.goal},
                      {"success", e.success},
                      {"final_phase", e.phase},
                      {"sim_s", e.sim_s},
                      {"failure", e.failure}});
    if (records_.size() <= 10) host().report_json("episode_list", list.dump());
    const std::filesystem::path out = host().output_dir();
    if (!out.empty() && !records_.empty()) {
      write_episodes_csv((out / "episodes.csv").string(), records_);
      write_success_plot((out / "enactive_eval.png").string(), s);
    }
  }

 private:
  int32_t body_index(const std::string& name) {
    const int32_t i = host().find_body(name);
    if (i < 0)
      throw std::runtime_error("enactive_eval: the world has no object '" + name +
                               "' (parameters objects and basket name the scene's bodies)");
    return i;
  }

  void enter(Stage stage, double t) { stage_ = stage, stage_start_ = t; }

  void stream_audio(double t) {
    if (!voice_) return;
    const auto heard_until = static_cast<int64_t>(t * voice_->sample_rate());
    while (voice_->next_sample() + voice_->block_size() <= heard_until)
      audio_.publish(voice_->next_block());
  }

  void read_phase(const std::string& json) {
    const nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
    if (j.is_discarded()) return;
    seq_ = {j.value("phase", ""),   j.value("command", ""),        j.value("goal", ""),
            j.value("failure", ""), j.value("commands_heard", 0L), j.value("complete", false)};
  }

  // Each episode draws its command, layout and voice from its own stream, seeded from the run's
  // seed and the episode's number: episode k of a seed is the same whether the run starts at 0
  // or at k (first_episode), and a re-layout in one episode does not change the next ones.
  void begin_draws() {
    episode_random_.seed(draw_seed_ ^
                         (0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(episode_ + 1)));
  }
  double draw_uniform() { return static_cast<double>(episode_random_() >> 11) * 0x1.0p-53; }

  std::vector<Spot> draw_layout() {
    std::vector<Spot> clear;
    if (basket_body_ >= 0) {
      const auto basket = host().body_pose(basket_body_);
      clear.push_back({basket[0], basket[1]});
    }
    return random_layout(
        object_bodies_.size(), region_, min_distance_, clear, basket_clearance_,
        [this] { return draw_uniform(); }, reach_region_, reach_clearance_);
  }

  // The named object goes first, into reach_region: the arm's learnt reach on the table is a
  // strip near its edge, narrower than the region the other objects share.
  void lay_out(size_t named) {
    std::vector<size_t> order{named};
    for (size_t i = 0; i < object_bodies_.size(); ++i)
      if (i != named) order.push_back(i);
    const auto spots = draw_layout();
    placed_named_ = spots.front();
    for (size_t k = 0; k < spots.size(); ++k)
      host().place_body(body_index(object_bodies_[order[k]]),
                        {spots[k].x, spots[k].y, rest_poses_[order[k]][2], 1, 0, 0, 0});
  }

  // The fixed layout with a reach spot: the named object and the one lying at the spot change
  // places, as an experimenter puts what they name in front of the robot's hand.
  void hand_over(size_t named) {
    std::vector<cubsim::Pose> poses = rest_poses_;
    for (size_t i = 0; i < poses.size(); ++i)
      if (i != named &&
          std::hypot(poses[i][0] - reach_spot_->x, poses[i][1] - reach_spot_->y) < 0.03)
        std::swap(poses[i][0], poses[named][0]), std::swap(poses[i][1], poses[named][1]);
    poses[named][0] = reach_spot_->x, poses[named][1] = reach_spot_->y;
    for (size_t i = 0; i < poses.size(); ++i)
      host().place_body(body_index(object_bodies_[i]), poses[i]);
  }

  // The named object is no longer where it was put (more than 2 cm off, or fallen).
  bool displaced() {
    const auto p = host().body_pose(body_index(object_bodies_[named_body(next_command_)]));
    const auto rest = rest_poses_[named_body(next_command_)];
    return std::hypot(p[0] - placed_named_.x, p[1] - placed_named_.y) > 0.02 ||
           std::abs(p[2] - rest[2]) > 0.02;
  }

  Command draw_command() {
    const auto& all = cubsim::enactive::all_commands();
    return commands_.empty() ? all[static_cast<size_t>(episode_random_() % all.size())]
                             : commands_[static_cast<size_t>(episode_) % commands_.size()];
  }

  void say_command(double t) {
    const Command command = next_command_;
    heard_before_ = seq_.heard;
    if (!command_pbs_.empty()) {  // hear=text: what speech would publish, hearing it right
      const auto& pb = command_pbs_.at(command.text);
      pb_.publish({{pb[0], pb[1]}, {"pb1", "pb2"}});
      word_.publish({heard_word_message(command.text)});
      host().info("enactive_eval: t=" + seconds(t) + " s episode " + std::to_string(episode_) +
                  ": gives \"" + command.text + "\" as text");
      return begin_episode(command, "text", t);
    }
    const std::string voice = voices_[static_cast<size_t>(episode_random_() % voices_.size())];
    voice_->say(command.text, voice, static_cast<int64_t>(t * voice_->sample_rate()));
    host().info("enactive_eval: t=" + seconds(t) + " s episode " + std::to_string(episode_) +
                ": says \"" + command.text + "\" (voice " + voice + ")");
    begin_episode(command, voice, t);
  }

  // With speak false, the command comes from elsewhere (the microphone's schedule) and the
  // episode starts when the sequencer hears something.
  void begin_episode(const Command& command, const std::string& voice, double t) {
    record_ = {};
    record_.index = episode_;
    record_.command = command.text;
    record_.voice = voice;
    record_.said_at = t;
    command_ = command;
    record_.object_start = named_position();
    touched_.clear();
    enter(Stage::Listen, t);
  }

  void watch_contacts() {
    const auto m = contacts_.take_new();
    if (!m) return;
    for (size_t i = 0; i < object_bodies_.size(); ++i)
      if (!hand_bodies_touching(m->payload, object_bodies_[i], hand_prefixes_).empty())
        touched_.insert(i);
    last_contacts_ = m->payload;
  }

  // "random": empty (a random one of the 28 per episode); otherwise commands separated by ';'.
  static std::vector<Command> split_commands(const std::string& text) {
    std::vector<Command> out;
    if (text == "random") return out;
    std::istringstream parts(text);
    std::string part;
    while (std::getline(parts, part, ';')) {
      part.erase(0, part.find_first_not_of(' '));
      part.erase(part.find_last_not_of(' ') + 1);
      const auto c = cubsim::enactive::parse_command(part);
      if (!c)
        throw std::runtime_error("enactive_eval: command '" + part +
                                 "' is none of the 28 commands of thesis Table 21 (or 'random')");
      out.push_back(*c);
    }
    if (out.empty()) throw std::runtime_error("enactive_eval: parameter command is empty");
    return out;
  }

  size_t named_body(const Command& c) const {
    std::string body = c.object.text();
    std::replace(body.begin(), body.end(), ' ', '_');
    const auto it = std::find(object_bodies_.begin(), object_bodies_.end(), body);
    if (it == object_bodies_.end())
      throw std::runtime_error("enactive_eval: '" + c.text + "' names " + body +
                               ", which is not in parameter objects");
    return static_cast<size_t>(it - object_bodies_.begin());
  }

  // For each object, whether the command's goal happened to it.
  std::vector<bool> achieved() {
    std::vector<bool> out(object_bodies_.size(), false);
    const auto left = left_eye_.latest();
    std::optional<size_t> nearest;
    double nearest_px = 1e9;
    for (size_t i = 0; i < object_bodies_.size(); ++i) {
      const auto pose = host().body_pose(body_index(object_bodies_[i]));
      switch (command_.goal) {
        case Goal::Drop:
          out[i] = in_basket({pose[0], pose[1], pose[2], pose[3], pose[4], pose[5], pose[6]},
                             basket_with_pose());
          break;
        case Goal::Grasp:
          out[i] =
              hand_bodies_touching(last_contacts_, object_bodies_[i], hand_prefixes_).size() >= 2;
          break;
        case Goal::Reach:
          out[i] = touched_.count(i) > 0;
          break;
        case Goal::Idle:
          if (left) {
            const double px = pixels_from_centre(left->payload, {pose[0], pose[1], pose[2]});
            if (px >= 0 && px < nearest_px) nearest_px = px, nearest = i;
          }
          break;
      }
    }
    if (command_.goal == Goal::Idle && nearest && nearest_px <= fixation_px_) out[*nearest] = true;
    return out;
  }

  std::array<double, 3> named_position() {
    const auto p = host().body_pose(body_index(object_bodies_[named_body(command_)]));
    return {p[0], p[1], p[2]};
  }

  Basket basket_with_pose() {
    Basket b = basket_;
    const auto p = host().body_pose(basket_body_);
    std::copy(p.begin(), p.end(), b.pose.begin());
    return b;
  }

  void judge(double t, const std::string& failure) {
    record_verdict(t, failure);
    if (!speak_) {  // the next command comes when it is scheduled; the sequencer takes it
      heard_before_ = std::max(heard_before_ + 1, seq_.heard - 1);
      if (seq_.heard > heard_before_) {  // already heard: it begins now
        ++episode_;
        if (episode_ < first_episode_ + episodes_)
          begin_episode(commands_[static_cast<size_t>(episode_) % commands_.size()], "microphone",
                        t);
        return;
      }
      return next_episode(t);
    }
    reset_.publish({"reset"});
    enter(Stage::Reset, t);
  }

  void record_verdict(double t, const std::string& failure) {
    const std::vector<bool> done = achieved();
    const size_t named = named_body(command_);
    record_.success = done[named];
    for (size_t i = 0; i < done.size(); ++i)
      if (i != named && done[i]) record_.wrong_object = !record_.success || record_.wrong_object;
    record_.heard = seq_.heard > heard_before_ ? seq_.command : "";
    record_.goal = seq_.heard > heard_before_ ? seq_.goal : "";
    record_.phase = seq_.phase;
    record_.failure = record_.success ? "" : (failure.empty() ? "outcome not reached" : failure);
    record_.sim_s = t - record_.said_at;
    record_.object_end = named_position();
    records_.push_back(record_);
    host().info("enactive_eval: t=" + seconds(t) + " s episode " + std::to_string(episode_) +
                ": \"" + record_.command + "\" heard as \"" + record_.heard + "\", goal " +
                (record_.goal.empty() ? "none" : record_.goal) + ": " +
                (record_.success ? "success" : "FAILURE (" + record_.failure + ")") +
                (record_.wrong_object ? ", wrong object" : "") +
                (record_.success
                     ? ""
                     : "; the " + command_.object.text() + " " + where(record_.object_start) +
                           " -> " + where(record_.object_end)));
    stage_ = Stage::Finished;
  }

  void next_episode(double t) {
    ++episode_;
    if (episode_ < first_episode_ + episodes_)
      return enter(speak_ ? Stage::Layout : Stage::Settle, t);
    enter(Stage::Finished, t);
    host().request_stop(false, "enactive_eval: " + std::to_string(episodes_) + " episode(s) done");
  }

  static std::string where(const std::array<double, 3>& p) {
    char text[64];
    std::snprintf(text, sizeof text, "(%.3f %.3f %.3f)", p[0], p[1], p[2]);
    return text;
  }

  static std::string seconds(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", t);
    return text;
  }

  std::vector<Command> commands_;
  int episodes_ = 1, episode_ = 0, first_episode_ = 0;
  uint64_t draw_seed_ = 0;
  std::mt19937_64 episode_random_;
  bool random_layout_ = false, speak_ = true;
  double say_at_ = 2, episode_timeout_ = 60, fixation_px_ = 20, settle_s_ = 0.6;
  double min_distance_ = 0.085, basket_clearance_ = 0.16;
  std::vector<std::string> voices_, object_bodies_, hand_prefixes_;
  std::vector<cubsim::Pose> rest_poses_;
  std::optional<Spot> reach_spot_;
  Spot placed_named_{0, 0};  // where the random layout put the named object
  int relayouts_ = 0;
  double reach_clearance_ = 0.12;
  int32_t basket_body_ = -1;
  Basket basket_;
  Region region_{};
  std::optional<Region> reach_region_;
  Command next_command_{};
  std::optional<Voice> voice_;
  cubsim::Output<cubsim::Audio> audio_;
  CommandPbs command_pbs_;  // hear=text only
  cubsim::Output<cubsim::Vector> pb_;
  cubsim::Output<Text> word_;
  cubsim::Input<Text> phase_;
  cubsim::Output<Text> reset_;
  cubsim::Input<cubsim::Contacts> contacts_;
  cubsim::Input<cubsim::Image> left_eye_;
  Stage stage_ = Stage::Layout;
  double stage_start_ = 0;
  SequencerView seq_;
  long heard_before_ = 0;
  Command command_{};
  EpisodeRecord record_;
  std::vector<EpisodeRecord> records_;
  std::set<size_t> touched_;
  cubsim::Contacts last_contacts_;
  std::chrono::steady_clock::time_point wall_start_;
  std::clock_t cpu_start_ = 0;
};

}  // namespace

CUBSIM_PLUGIN(EnactiveEvalPlugin, "enactive_eval", "1.0.0", CUBSIM_KIND_COGNITIVE,
              "Says enactive commands, watches the task sequencer and judges from the truth")
