// One episode of the enactive evaluation as it is reported and written to episodes.csv.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace enactive_eval {

struct EpisodeRecord {
  int index = 0;
  std::string command, voice, heard, goal, phase, failure;
  bool success = false, wrong_object = false;
  double said_at = 0, sim_s = 0;  // when the command was said; from then to the verdict
  // The named object's true centre (world, m) when the command was given and at the verdict.
  std::array<double, 3> object_start{}, object_end{};
};

struct EvaluationSummary {
  int episodes = 0;
  double success_rate = 0, wrong_object_rate = 0, mean_episode_sim_s = 0;
  // What is not speech's doing: the share of episodes whose command was heard right, the success
  // rate over those, and how often goal selection gave the goal of the command it heard.
  double heard_right_rate = 0, success_rate_when_heard_right = 0, goal_selection_accuracy = 0;
  std::vector<std::pair<std::string, double>> success_rate_by_goal;  // idle, reach, grasp, drop
};

EvaluationSummary summarise(const std::vector<EpisodeRecord>& episodes);
void write_episodes_csv(const std::string& path, const std::vector<EpisodeRecord>& episodes);
// A bar per goal: its success rate, with the episode count.
void write_success_plot(const std::string& path, const EvaluationSummary& summary);

}  // namespace enactive_eval
