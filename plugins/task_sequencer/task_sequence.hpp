// The task sequencer's state machine (thesis section 6.5.2): turns a heard command and the goal
// the goal selection network chose into behaviour, phase by phase.
//
//   idle  = attend the named object and keep looking at it;
//   reach = attend, reach it, touch it (close and open the fingers), go home;
//   grasp = attend, reach, grasp, lift (and keep holding it up);
//   drop  = attend, reach, grasp, lift, find the basket by its colour, reach above it, release
//           (the grasp inverted), go home.
//
// Nothing happens before a command is heard: an object in view is not enough. Pure logic on what
// the plugin read this tick, so that it can be tested without a host.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "enactive/commands.hpp"
#include "enactive/seen_objects.hpp"

namespace task_sequencer {

using cubsim::enactive::Command;
using cubsim::enactive::Goal;
using cubsim::enactive::SeenObject;
using Position = std::array<double, 3>;
using HeadPosture = std::array<double, 6>;

enum class Phase {
  Waiting,      // no command heard yet
  Attend,       // turning the head and eyes to the named object
  SelectGoal,   // fixated: waiting for the goal selection network's answer
  Fixate,       // goal idle: keep looking (the sequence is complete)
  Reach,        // hand to the object
  Grasp,        // closing the hand
  Holding,      // goal grasp: keep holding it lifted (complete)
  Lift,         // hand and object up from the table
  FindBasket,   // attend the basket's colour
  ReachBasket,  // hand above the basket
  Release,      // opening the hand
  Home,         // arm home, gaze home
  Done,         // complete, arm home
  Failed,       // a phase did not complete; see failure()
  Touch,        // goal reach: the fingers close on the object once, then open (the open hand's
                // grasp point is between the thumb and the fingers, touching nothing)
};
const char* phase_name(Phase phase);

struct Gaze {
  bool tracking = false;
  double error_x_px = 0, error_y_px = 0;
};
struct GoalDecision {
  Goal goal = Goal::Idle;
  long command = 0;  // how many commands goal selection has heard
};
struct ReachingStatus {
  bool moving = false, done = false;
  Position target{};
  double stamp = 0;
};
struct GraspingStatus {
  int state = 0;  // 0 open, 1 closing, 2 closed, 3 releasing
  bool done = false, holding = false;
  double stamp = 0;
};

// What the plugin read this tick; a field is set only when its port has a new message.
struct Perception {
  double time = 0;
  std::optional<std::string> heard;  // a recognised word (never empty)
  bool reset = false;                // end the current sequence: let go, go home
  std::optional<std::vector<SeenObject>> objects;
  std::optional<Gaze> gaze;
  std::optional<GoalDecision> goal;
  std::optional<ReachingStatus> reaching;
  std::optional<GraspingStatus> grasping;
};

// What to publish this tick; unset fields publish nothing.
struct Actions {
  std::optional<std::string> attend;     // /vision/attend
  std::optional<Position> reach_target;  // /reaching/target (0 0 0 = home: sent as no values)
  std::optional<double> approach;        // with reach_target: this move's approach height (m)
  std::optional<std::string> grasp;      // /grasping/command: grasp | release
};

struct SequencerSettings {
  std::vector<std::string> colours{"red", "yellow", "green", "blue", "magenta"};
  std::string basket_colour = "magenta";
  double image_width = 320, image_height = 240;
  double fixation_px = 10;          // gaze error under which the target counts as centred
  double fixation_s = 0.4;          // how long it must stay centred
  Position object_offset{0, 0, 0};  // added to the object's position for reaching it
  // ...and for a ball, this too. Near the robot (x 0.19-0.20 m) the learnt reach lands the
  // hand point 5-6 mm above the target, the fingers close above the ball's equator and squeeze
  // it out onto the table; aimed 6 mm lower it is held (measured: docs/enactive.md).
  Position ball_offset{0, 0, -0.006};
  // Objects rest on the table: a reach target below table_top + lowest_centre (stereo depth
  // errors of 1-2 cm at 0.4 m) is raised to it, so that the hand does not press on the table.
  std::optional<double> table_top;  // root frame z, m
  double lowest_centre = 0.02;
  // ...and a basket seen higher than table_top + highest_basket is something in front of it
  // (the lifted hand and the object in it), not the basket.
  double highest_basket = 0.10;
  Position lift_offset{0, 0, 0.10};  // from the object's position, once grasped
  // The lift goes straight up: with reaching's approach from 8 cm above the lift target, the
  // hand rose 18 cm and came down again, sweeping 4-5 cm sideways, and flung balls out.
  double lift_approach = 0;
  Position basket_offset{0, 0, 0.15};  // from the basket's position (with table_top: its floor)
  double phase_timeout_s = 15;
  // The basket's place is the median of where it was seen on the table (its latest 400
  // sightings, from the home gaze on) and of its fixation; after this long looking for the basket
  // without fixating it (the arm and the object in hand hide part of it), of the former alone.
  double basket_search_s = 4;
  // The basket does not move: with this many sightings on the table already (the home gaze sees
  // it before any command) its place is known when the lift ends, and the hand goes there at
  // once. A held ball or bear slips out of a hand kept still (measured: 2.5-3.5 s into the
  // 4-s basket search), so the carry must not wait for a fixation. 0: always look first.
  int basket_sightings = 20;
  double target_match_m = 0.002;  // a reaching status belongs to our target within this
  // A grasp that closes on nothing (no skin contact), or leaves the object on the table (vision
  // sees one of its colour on the table within left_behind_m of where it was: twice in the
  // lift_check_s after the lift, or three times from then until the hand is above the basket),
  // is tried again from the start (attend, reach, grasp) — up to grasp_attempts in all.
  int grasp_attempts = 3;
  double lift_check_s = 0.5;
  double left_behind_m = 0.08;  // a ball rolls a few cm as the fingers let it go
  // Search: when vision has not reported the named object for search_after_s, the head scans
  // these postures (vision's `look`: neck pitch, roll, yaw, eyes tilt, version, vergence, deg),
  // search_hold_s each, until it is seen; the phase timeout bounds the search.
  double search_after_s = 0.5;
  double search_hold_s = 1.0;
  std::vector<HeadPosture> search_postures{{-38, 0, -18, -34, 0, 0}, {-38, 0, -32, -30, 0, 0},
                                           {-38, 0, -4, -30, 0, 0},  {-38, 0, -36, -18, 0, 0},
                                           {-38, 0, 0, -18, 0, 0},   {-30, 0, -18, -10, 0, 0}};
};

struct PhaseEntry {
  std::string name;
  double time;
};

class TaskSequence {
 public:
  explicit TaskSequence(SequencerSettings settings);

  Actions update(const Perception& in);

  Phase phase() const { return phase_; }
  const std::vector<PhaseEntry>& phases() const { return log_; }
  const std::optional<Command>& command() const { return command_; }
  const std::optional<Goal>& goal() const { return goal_; }
  const std::string& failure() const { return failure_; }
  long commands_heard() const { return heard_; }
  // Search postures looked from for the current command (0: the object was in view).
  long search_steps() const { return search_steps_; }
  // Grasp attempts for the current command (1: no retry), and why the last retry was made.
  int attempt() const { return attempt_; }
  const std::string& retry_reason() const { return retry_reason_; }
  // True once the current command's sequence is over (Fixate, Holding, Done or Failed).
  bool complete() const;
  const std::optional<Position>& object_position() const { return object_position_; }
  // The last reach target sent (0 0 0: home).
  const Position& reach_target() const { return sent_target_; }

 private:
  void enter(Phase phase, double time, Actions& out);
  void hear(const std::string& word, double time, Actions& out);
  void reset(double time, Actions& out);
  bool put_away(double time, Actions& out);
  void command_hand(const std::string& command, double time, Actions& out);
  void start(double time, Actions& out);
  void attend_named(Actions& out, const std::string& colour, const std::optional<size_t>& seen);
  // Advances fixation on the object `name` refers to (nothing: the basket); true once fixated.
  bool fixated(const Perception& in, const std::optional<cubsim::enactive::ObjectName>& name,
               Actions& out);
  // Attend: while the named object is out of sight, scans the search postures.
  void search(const Perception& in, Actions& out);
  bool reached(const Perception& in) const;
  bool on_the_table(const Position& basket) const;
  bool left_behind() const;
  bool at_the_basket(const SeenObject& o) const;
  bool unmistakable(const SeenObject& o) const;
  // Where the hand goes for the named object: its fixated position and the offsets.
  Position object_target() const;
  void reach(const Position& target, double time, Actions& out);
  void fail(const std::string& why, double time, Actions& out);
  // Lets go, goes home and starts the command again, or fails when no attempt is left.
  void retry(const std::string& why, double time, Actions& out);
  void step_phase(const Perception& in, Actions& out);

  SequencerSettings s_;
  Phase phase_ = Phase::Waiting;
  double phase_start_ = 0;
  std::vector<PhaseEntry> log_;
  std::optional<Command> command_, pending_;
  std::optional<Goal> goal_;
  std::string failure_;
  long heard_ = 0;
  std::vector<SeenObject> objects_;
  std::optional<Gaze> gaze_;
  std::optional<double> centred_since_;
  double last_hint_ = -1;
  double named_seen_at_ = 0;  // when vision last reported the named object (or Attend began)
  std::optional<size_t> search_step_;  // the posture being looked from, while searching
  double search_step_since_ = 0;
  long search_steps_ = 0;
  int attempt_ = 1;                  // of the grasp, for the current command
  std::optional<double> lifted_at_;  // when the lift target was reached
  int left_behind_frames_ = 0;
  std::string retry_reason_;
  std::vector<Position> fixated_positions_;
  std::optional<Position> object_position_, basket_position_;
  std::vector<Position>
      basket_seen_;  // where the basket was seen after the command, before the reach
  Position sent_target_{};
  double sent_time_ = 0;
  bool hand_closed_ = false, arm_away_ = false;
};

}  // namespace task_sequencer
