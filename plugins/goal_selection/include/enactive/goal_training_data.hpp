// The goal selection network's training set: for each of the 28 commands, its learned PB from the
// speech model, joined with the vision plugin's features of the named object as recorded on the
// enactive scene (/vision/objects written by port_recorder), one sample per recorded view.
#ifndef CUBSIM_ENACTIVE_GOAL_TRAINING_DATA_HPP
#define CUBSIM_ENACTIVE_GOAL_TRAINING_DATA_HPP

#include <Eigen/Dense>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "enactive/goal_network.hpp"
#include "enactive/seen_objects.hpp"

namespace cubsim::enactive {

// The frames of a port_recorder CSV of /vision/objects (header, then time, count, 10 values per
// object). Throws std::runtime_error naming the file and line for a malformed row.
std::vector<std::vector<SeenObject>> read_recorded_objects(const std::filesystem::path& csv);

using ObjectViews = std::map<std::string, std::vector<std::array<double, kFeatureCount>>>;

// Per object name ("blue cube"), the features of every `stride`-th frame in which select_object
// found it. Throws std::runtime_error naming the objects never seen.
ObjectViews object_views(const std::vector<std::vector<SeenObject>>& frames,
                         const std::vector<std::string>& colours, int stride);

// One sample per command and view of its object. `pbs` maps each command text to its PB; a
// command missing from it is an error naming it.
std::vector<GoalSample> goal_samples(const std::map<std::string, Eigen::Vector2d>& pbs,
                                     const ObjectViews& views);

}  // namespace cubsim::enactive

#endif  // CUBSIM_ENACTIVE_GOAL_TRAINING_DATA_HPP
