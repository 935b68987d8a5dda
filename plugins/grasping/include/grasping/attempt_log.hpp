// The record of grasping attempts: one row per attempt, written as CSV, and the thesis's two
// training plots (Figure 48: reward per attempt; Figure 49: running counts of objects used,
// grabbed and lost).
#ifndef GRASPING_ATTEMPT_LOG_HPP
#define GRASPING_ATTEMPT_LOG_HPP

#include <filesystem>
#include <string>
#include <vector>

namespace grasping {

struct Attempt {
  int number = 0;
  std::string object;
  int position = 0;
  bool on_support = false;  // stood on the table top rather than held under the hand
  int held_steps = 0;       // of the hold test's maximum
  double reward = 0;        // in [0, 1]; 0 = dropped at once
  bool grabbed = false;
  int touching = 0;   // sensors on when the hand had closed
  double pushed = 0;  // m the object moved in the hand's frame while the fingers closed
  bool carried = false;
  bool released = false;  // the object had left the hand after `release`
};

class AttemptLog {
 public:
  void add(const Attempt& attempt) { attempts_.push_back(attempt); }
  // The outcome of the release that follows the last attempt.
  void set_last_released(bool released) { attempts_.back().released = released; }
  const std::vector<Attempt>& attempts() const { return attempts_; }

  void write_csv(const std::filesystem::path& file) const;
  void write_reward_plot(const std::filesystem::path& file) const;
  void write_count_plot(const std::filesystem::path& file) const;

 private:
  std::vector<Attempt> attempts_;
};

}  // namespace grasping

#endif  // GRASPING_ATTEMPT_LOG_HPP
