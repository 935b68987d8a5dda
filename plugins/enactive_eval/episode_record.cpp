#include "episode_record.hpp"

#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "enactive/commands.hpp"

namespace enactive_eval {

namespace {

std::string goal_of(const std::string& command) {
  const auto c = cubsim::enactive::parse_command(command);
  return c ? cubsim::enactive::goal_name(c->goal) : "unknown";
}

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

}  // namespace

EvaluationSummary summarise(const std::vector<EpisodeRecord>& episodes) {
  EvaluationSummary s;
  s.episodes = static_cast<int>(episodes.size());
  if (episodes.empty()) return s;
  std::map<std::string, std::pair<int, int>> by_goal;  // successes, episodes
  double time = 0;
  int heard_right = 0, heard_right_success = 0, heard = 0, goal_right = 0;
  for (const EpisodeRecord& e : episodes) {
    if (!e.heard.empty() && !e.goal.empty()) {  // heard, and goal selection answered
      ++heard;
      goal_right += goal_of(e.heard) == e.goal;
    }
    if (e.heard == e.command) ++heard_right, heard_right_success += e.success;
    s.success_rate += e.success;
    s.wrong_object_rate += e.wrong_object;
    time += e.sim_s;
    auto& g = by_goal[goal_of(e.command)];
    g.first += e.success;
    ++g.second;
  }
  const double n = static_cast<double>(episodes.size());
  s.success_rate /= n;
  s.wrong_object_rate /= n;
  s.mean_episode_sim_s = time / n;
  s.heard_right_rate = heard_right / n;
  s.success_rate_when_heard_right =
      heard_right ? static_cast<double>(heard_right_success) / heard_right : 0;
  s.goal_selection_accuracy = heard ? static_cast<double>(goal_right) / heard : 0;
  for (const char* goal : cubsim::enactive::kGoalNames)
    if (by_goal.count(goal))
      s.success_rate_by_goal.emplace_back(
          goal, static_cast<double>(by_goal[goal].first) / by_goal[goal].second);
  return s;
}

void write_episodes_csv(const std::string& path, const std::vector<EpisodeRecord>& episodes) {
  std::ofstream out(path);
  out << "episode,command,voice,heard,goal,final_phase,success,wrong_object,said_at,sim_s,"
         "failure,object_x0,object_y0,object_z0,object_x1,object_y1,object_z1\n";
  for (const EpisodeRecord& e : episodes) {
    out << e.index << ',' << quoted(e.command) << ',' << e.voice << ',' << quoted(e.heard) << ','
        << e.goal << ',' << e.phase << ',' << e.success << ',' << e.wrong_object << ',' << e.said_at
        << ',' << e.sim_s << ',' << quoted(e.failure);
    for (const auto* p : {&e.object_start, &e.object_end})
      for (const double v : *p) out << ',' << v;
    out << '\n';
  }
}

void write_success_plot(const std::string& path, const EvaluationSummary& summary) {
  constexpr int kWidth = 520, kHeight = 340, kBase = 290, kTop = 50;
  cv::Mat3b image(kHeight, kWidth, cv::Vec3b(255, 255, 255));
  const cv::Scalar black(0, 0, 0);
  cv::putText(image,
              cv::format("enactive_eval: %d episodes, success %.2f, wrong object %.2f",
                         summary.episodes, summary.success_rate, summary.wrong_object_rate),
              {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black);
  cv::line(image, {40, kBase}, {kWidth - 20, kBase}, black);
  int x = 60;
  for (const auto& [goal, rate] : summary.success_rate_by_goal) {
    const int top = kBase - static_cast<int>((kBase - kTop) * rate);
    cv::rectangle(image, {x, top}, {x + 70, kBase}, cv::Scalar(60, 160, 60), cv::FILLED);
    cv::putText(image, goal, {x, kBase + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black);
    cv::putText(image, cv::format("%.2f", rate), {x + 10, top - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                black);
    x += 110;
  }
  cv::imwrite(path, image);
}

}  // namespace enactive_eval
