// PBs inferred by the speech model for spoken commands (what /speech/pb carries when the robot
// hears one), recorded from a speech corpus by goal_selection_pbs: one row per utterance. Goal
// selection learns from those of the training voices, so that the scatter of a PB inferred in a
// new voice around its command's learned PB does not change the goal, and is checked on those
// of voices no model was trained on.
#ifndef CUBSIM_ENACTIVE_HEARD_PBS_HPP
#define CUBSIM_ENACTIVE_HEARD_PBS_HPP

#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

#include "enactive/goal_network.hpp"
#include "enactive/goal_training_data.hpp"

namespace cubsim::enactive {

struct HeardPb {
  std::string command;  // what was said
  std::string voice;
  std::string heard;  // the speech model's best word (also when it rejected the utterance)
  bool rejected = true;
  Eigen::Vector2d pb{0, 0};
  // Heard as said and not rejected: the robot acts on the word, and goal selection on the PB.
  bool acted_on() const { return !rejected && heard == command; }
};

// CSV: header `command,voice,heard,rejected,pb1,pb2`, then one row per utterance.
void write_heard_pbs(const std::filesystem::path& csv, const std::vector<HeardPb>& rows);
// Throws std::runtime_error naming the file and line for a malformed row or an unknown command.
std::vector<HeardPb> read_heard_pbs(const std::filesystem::path& csv);

// Training samples: each heard PB that is acted on, joined with `views_per_pb` views of the
// named object (taken in turn through its views, so that every view is used about as often).
std::vector<GoalSample> heard_pb_samples(const std::vector<HeardPb>& rows, const ObjectViews& views,
                                         int views_per_pb);

struct HeardPbCheck {
  int pbs = 0;                     // heard PBs acted on
  int pbs_wrong = 0;               // of which some view of the object gets another goal
  double accuracy = 0;             // over every (PB, view) pair
  std::vector<std::string> wrong;  // "command (voice): goal" of the PBs wrong in some view
};

// Goal selection's answer for each acted-on heard PB with every view of the named object.
HeardPbCheck check_heard_pbs(const GoalNetwork& network, const std::vector<HeardPb>& rows,
                             const ObjectViews& views);

}  // namespace cubsim::enactive

#endif  // CUBSIM_ENACTIVE_HEARD_PBS_HPP
