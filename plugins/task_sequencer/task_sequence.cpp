#include "task_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace task_sequencer {

namespace {

using cubsim::enactive::ObjectName;

constexpr Position kHome{0, 0, 0};

Position plus(const Position& a, const Position& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

double distance(const Position& a, const Position& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// The median of each coordinate: one bad depth estimate must not move the reach target.
Position median(std::vector<Position> positions) {
  Position out{};
  for (size_t k = 0; k < 3; ++k) {
    std::vector<double> v;
    for (const Position& p : positions) v.push_back(p[k]);
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    out[k] = v[v.size() / 2];
  }
  return out;
}

}  // namespace

const char* phase_name(Phase phase) {
  static constexpr const char* kNames[] = {
      "waiting",     "attend",       "select_goal", "fixate", "reach", "grasp",  "holding", "lift",
      "find_basket", "reach_basket", "release",     "home",   "done",  "failed", "touch"};
  return kNames[static_cast<int>(phase)];
}

TaskSequence::TaskSequence(SequencerSettings settings) : s_(std::move(settings)) {}

bool TaskSequence::complete() const {
  return phase_ == Phase::Fixate || phase_ == Phase::Holding || phase_ == Phase::Done ||
         phase_ == Phase::Failed;
}

void TaskSequence::enter(Phase phase, double time, Actions& out) {
  phase_ = phase;
  phase_start_ = time;
  centred_since_.reset();
  fixated_positions_.clear();
  log_.push_back({phase_name(phase), time});
  (void)out;
}

Actions TaskSequence::update(const Perception& in) {
  Actions out;
  if (in.objects) {
    objects_ = *in.objects;
    const auto basket =
        cubsim::enactive::select_object(objects_, s_.colours, {s_.basket_colour, "basket"});
    // The basket stays put: every sighting on the table counts, those from the home gaze
    // before any command (nothing in front of it) included; the latest 400 are kept.
    if (basket && objects_[*basket].depth > 0 && on_the_table(objects_[*basket].root)) {
      basket_seen_.push_back(objects_[*basket].root);
      if (basket_seen_.size() > 400) basket_seen_.erase(basket_seen_.begin());
    }
  }
  if (in.gaze) gaze_ = in.gaze;
  if (in.reset) reset(in.time, out);
  if (in.heard) hear(*in.heard, in.time, out);
  step_phase(in, out);
  return out;
}

// A command is taken whatever the robot is doing; if the hand is closed or the arm away, it
// first lets go and goes home.
void TaskSequence::hear(const std::string& word, double time, Actions& out) {
  const auto command = cubsim::enactive::parse_command(word);
  if (!command) return;
  ++heard_;
  pending_ = command;
  attempt_ = 1;
  retry_reason_.clear();
  if (!put_away(time, out)) start(time, out);
}

// Lets go of what the hand holds, else brings the arm home; false when both are done already.
bool TaskSequence::put_away(double time, Actions& out) {
  if (hand_closed_) {
    command_hand("release", time, out);
    enter(Phase::Release, time, out);
    return true;
  }
  if (!arm_away_) return false;
  reach(kHome, time, out);
  enter(Phase::Home, time, out);
  return true;
}

void TaskSequence::command_hand(const std::string& command, double time, Actions& out) {
  out.grasp = command;
  sent_time_ = time;
  hand_closed_ = command == "grasp";
}

// Between episodes of an evaluation: whatever the robot is doing, it lets go, looks and goes
// home, and then waits.
void TaskSequence::reset(double time, Actions& out) {
  pending_.reset();
  out.attend = "none";
  if (!put_away(time, out)) enter(Phase::Done, time, out);
}

void TaskSequence::start(double time, Actions& out) {
  command_ = pending_;
  pending_.reset();
  goal_.reset();
  failure_.clear();
  object_position_.reset();
  basket_position_.reset();
  enter(Phase::Attend, time, out);
  named_seen_at_ = time;
  search_step_.reset();
  search_steps_ = 0;
  attend_named(out, command_->object.colour,
               cubsim::enactive::select_object(objects_, s_.colours, command_->object));
}

void TaskSequence::attend_named(Actions& out, const std::string& colour,
                                const std::optional<size_t>& seen) {
  if (!seen) {  // hold the home gaze until vision sees it, rather than look at another one
    out.attend = "none";
    return;
  }
  char text[96];
  std::snprintf(text, sizeof text, "%s %.4f %.4f", colour.c_str(), objects_[*seen].image_x,
                objects_[*seen].image_y);
  out.attend = text;
}

void TaskSequence::search(const Perception& in, Actions& out) {
  if (!in.objects || s_.search_postures.empty()) return;
  if (cubsim::enactive::select_object(objects_, s_.colours, command_->object)) {
    named_seen_at_ = in.time;
    search_step_.reset();  // fixated() turns the gaze to it
    return;
  }
  if (in.time - named_seen_at_ < s_.search_after_s) return;
  if (search_step_ && in.time - search_step_since_ < s_.search_hold_s) return;
  search_step_ = search_step_ ? (*search_step_ + 1) % s_.search_postures.size() : 0;
  search_step_since_ = in.time;
  ++search_steps_;
  const HeadPosture& p = s_.search_postures[*search_step_];
  char text[128];
  std::snprintf(text, sizeof text, "look %.1f %.1f %.1f %.1f %.1f %.1f", p[0], p[1], p[2], p[3],
                p[4], p[5]);
  out.attend = text;
}

bool TaskSequence::fixated(const Perception& in, const std::optional<ObjectName>& name,
                           Actions& out) {
  if (!in.objects || !gaze_) return false;
  std::optional<size_t> seen;
  if (name) {
    seen = cubsim::enactive::select_object(objects_, s_.colours, *name);
  } else {  // the basket: the largest object of its colour
    seen = cubsim::enactive::select_object(objects_, s_.colours, {s_.basket_colour, "basket"});
  }
  if (!seen) {
    centred_since_.reset();
    return false;
  }
  const SeenObject& o = objects_[*seen];
  const auto hint = [&] {
    if (in.time - last_hint_ > 0.5) {
      attend_named(out, name ? name->colour : s_.basket_colour, seen);
      last_hint_ = in.time;
    }
  };
  if (!gaze_->tracking) {
    centred_since_.reset();
    hint();
    return false;
  }
  // Where the tracked object is: the gaze error is measured from the image centre.
  const double tracked_x = 0.5 + gaze_->error_x_px / s_.image_width,
               tracked_y = 0.5 + gaze_->error_y_px / s_.image_height;
  const double apart_px = std::hypot((o.image_x - tracked_x) * s_.image_width,
                                     (o.image_y - tracked_y) * s_.image_height);
  if (apart_px > 3 * s_.fixation_px) {  // the tracker holds another object of that colour
    centred_since_.reset();
    hint();
    return false;
  }
  if (std::hypot(gaze_->error_x_px, gaze_->error_y_px) > s_.fixation_px) {
    centred_since_.reset();
    fixated_positions_.clear();
    return false;
  }
  if (!centred_since_) centred_since_ = in.time;
  if (o.depth > 0) fixated_positions_.push_back(o.root);  // no disparity, no position
  if (fixated_positions_.empty()) return false;
  return in.time - *centred_since_ >= s_.fixation_s;
}

Position TaskSequence::object_target() const {
  const Position target = plus(*object_position_, s_.object_offset);
  return command_->object.shape == "ball" ? plus(target, s_.ball_offset) : target;
}

void TaskSequence::reach(const Position& target, double time, Actions& out) {
  out.reach_target = target;
  sent_target_ = target;
  sent_time_ = time;
  arm_away_ = distance(target, kHome) > 0;
}

// The skin cannot tell (a cube held between the thumb and the fingers' sides touches no
// sensor), but the eyes can: an object of the named colour still lying on the table where the
// hand took it was not lifted. A ball that the closing or lifting hand pushed away lies further
// off: it counts wherever it lies when its shape is beyond doubt, so that the next attempt goes
// to where it now is. Nothing at the basket counts: that is the object in the hand above it,
// low and round as a ball on the table looks, or already in it.
bool TaskSequence::left_behind() const {
  if (!s_.table_top) return false;
  const int colour =
      static_cast<int>(std::find(s_.colours.begin(), s_.colours.end(), command_->object.colour) -
                       s_.colours.begin());
  for (const SeenObject& o : objects_) {
    if (o.colour != colour || o.depth <= 0 || at_the_basket(o)) continue;
    const bool on_table = o.root[2] < *s_.table_top + s_.lowest_centre + 0.03;
    const double apart =
        std::hypot(o.root[0] - (*object_position_)[0], o.root[1] - (*object_position_)[1]);
    if (on_table && (apart < s_.left_behind_m || unmistakable(o))) return true;
  }
  return false;
}

bool TaskSequence::at_the_basket(const SeenObject& o) const {
  return basket_position_ && std::hypot(o.root[0] - (*basket_position_)[0],
                                        o.root[1] - (*basket_position_)[1]) < s_.left_behind_m;
}

// Whether a seen object of the named colour can only be the named object, wherever it lies:
// the bear is the only yellow object; a ball rounder than any cube was ever seen, a cube less
// round than any ball (cubes 0.75-0.89, spheres 0.87-0.97 on the enactive scene).
bool TaskSequence::unmistakable(const SeenObject& o) const {
  const std::string& shape = command_->object.shape;
  if (shape == "ball") return o.roundness > cubsim::enactive::kMostCubeRoundness;
  if (shape == "cube") return o.roundness < cubsim::enactive::kLeastBallRoundness;
  return true;
}

bool TaskSequence::on_the_table(const Position& basket) const {
  return !s_.table_top || basket[2] <= *s_.table_top + s_.highest_basket;
}

bool TaskSequence::reached(const Perception& in) const {
  if (!in.reaching) return false;
  const ReachingStatus& r = *in.reaching;
  // Going home, reaching keeps reporting its last target.
  const bool home = distance(sent_target_, kHome) == 0;
  return r.stamp > sent_time_ && r.done && !r.moving &&
         (home || distance(r.target, sent_target_) <= s_.target_match_m);
}

void TaskSequence::fail(const std::string& why, double time, Actions& out) {
  failure_ = std::string(phase_name(phase_)) + ": " + why;
  if (hand_closed_) out.grasp = "release";
  hand_closed_ = false;
  reach(kHome, time, out);
  out.attend = "none";
  enter(Phase::Failed, time, out);
}

void TaskSequence::retry(const std::string& why, double time, Actions& out) {
  if (attempt_ >= s_.grasp_attempts)
    return fail(why + " (attempt " + std::to_string(attempt_) + " of " +
                    std::to_string(s_.grasp_attempts) + ")",
                time, out);
  ++attempt_;
  retry_reason_ = why;
  log_.push_back({"retry", time});
  pending_ = command_;
  command_hand("release", time, out);
  enter(Phase::Release, time, out);
}

void TaskSequence::step_phase(const Perception& in, Actions& out) {
  const double t = in.time;
  const bool timed_out = t - phase_start_ > s_.phase_timeout_s;
  const auto grasp_done = [&](int state) {
    return in.grasping && in.grasping->stamp > sent_time_ && in.grasping->done &&
           in.grasping->state == state;
  };
  switch (phase_) {
    case Phase::Waiting:
    case Phase::Fixate:
    case Phase::Holding:
    case Phase::Done:
    case Phase::Failed:
      return;
    case Phase::Attend:
      search(in, out);
      if (fixated(in, command_->object, out)) {
        object_position_ = median(fixated_positions_);
        if (s_.table_top)
          (*object_position_)[2] =
              std::max((*object_position_)[2], *s_.table_top + s_.lowest_centre);
        enter(Phase::SelectGoal, t, out);
      } else if (timed_out) {
        fail("the " + command_->object.text() + " was never fixated" +
                 (search_steps_ > 0
                      ? " (not found from " + std::to_string(search_steps_) + " search postures)"
                      : ""),
             t, out);
      }
      return;
    case Phase::SelectGoal:
      if (in.goal && in.goal->command == heard_) {
        goal_ = in.goal->goal;
        if (*goal_ == Goal::Idle) return enter(Phase::Fixate, t, out);
        reach(object_target(), t, out);
        enter(Phase::Reach, t, out);
      } else if (timed_out) {
        fail("goal selection gave no goal", t, out);
      }
      return;
    case Phase::Reach:
      if (reached(in)) {
        command_hand("grasp", t, out);
        if (*goal_ == Goal::Reach) return enter(Phase::Touch, t, out);
        enter(Phase::Grasp, t, out);
      } else if (timed_out) {
        fail("the arm did not reach the object", t, out);
      }
      return;
    case Phase::Touch:
      if (grasp_done(2)) {
        command_hand("release", t, out);
        enter(Phase::Release, t, out);
      } else if (timed_out) {
        fail("the hand did not close on the object", t, out);
      }
      return;
    case Phase::Grasp:
      if (grasp_done(2)) {
        if (!in.grasping->holding) return retry("the hand closed on nothing", t, out);
        if (*goal_ == Goal::Grasp) return enter(Phase::Holding, t, out);
        reach(plus(*object_position_, s_.lift_offset), t, out);
        out.approach = s_.lift_approach;
        enter(Phase::Lift, t, out);
        lifted_at_.reset();
        left_behind_frames_ = 0;
      } else if (timed_out) {
        fail("the hand did not close", t, out);
      }
      return;
    case Phase::Lift:
      if (!lifted_at_ && reached(in)) lifted_at_ = t;
      if (lifted_at_) {
        if (in.objects && left_behind()) ++left_behind_frames_;
        if (t - *lifted_at_ < s_.lift_check_s) return;
        if (left_behind_frames_ >= 2)
          return retry("the object stayed on the table as the hand lifted", t, out);
        out.attend = s_.basket_colour;
        enter(Phase::FindBasket, t, out);
      } else if (timed_out) {
        fail("the arm did not lift the object", t, out);
      }
      return;
    case Phase::FindBasket: {
      // The lifted hand hid the table below it; the object left there shows as the gaze turns.
      if (in.objects && left_behind() && ++left_behind_frames_ >= 3)
        return retry("the object was left on the table (seen on the way to the basket)", t, out);
      const bool fixated_basket = fixated(in, std::nullopt, out);
      std::erase_if(fixated_positions_, [&](const Position& p) { return !on_the_table(p); });
      const bool remembered = s_.basket_sightings > 0 &&
                              basket_seen_.size() >= static_cast<size_t>(s_.basket_sightings);
      if (remembered || (fixated_basket && !fixated_positions_.empty()) ||
          (t - phase_start_ >= s_.basket_search_s && !basket_seen_.empty())) {
        std::vector<Position> seen = basket_seen_;
        seen.insert(seen.end(), fixated_positions_.begin(), fixated_positions_.end());
        basket_position_ = median(seen);
        // It stands on the table: its height is known better than stereo gives it.
        if (s_.table_top) (*basket_position_)[2] = *s_.table_top;
        reach(plus(*basket_position_, s_.basket_offset), t, out);
        enter(Phase::ReachBasket, t, out);
      } else if (timed_out) {
        fail("the basket was never fixated", t, out);
      }
      return;
    }
    case Phase::ReachBasket:
      if (in.objects && left_behind() && ++left_behind_frames_ >= 3)
        return retry("the object was left on the table (seen on the way to the basket)", t, out);
      if (reached(in)) {
        command_hand("release", t, out);
        enter(Phase::Release, t, out);
      } else if (timed_out) {
        fail("the arm did not reach above the basket", t, out);
      }
      return;
    case Phase::Release:
      if (grasp_done(0)) {
        reach(kHome, t, out);
        out.attend = "none";
        enter(Phase::Home, t, out);
      } else if (timed_out) {
        fail("the hand did not open", t, out);
      }
      return;
    case Phase::Home:
      if (reached(in)) {
        arm_away_ = false;
        if (pending_) return start(t, out);
        enter(Phase::Done, t, out);
      } else if (timed_out) {
        fail("the arm did not return home", t, out);
      }
      return;
  }
}

}  // namespace task_sequencer
