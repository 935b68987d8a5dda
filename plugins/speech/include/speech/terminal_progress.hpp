// A one-line progress report for long training runs, drawn only when standard error is a
// terminal: in logs, test output and batch runs it stays silent.
#ifndef CUBSIM_SPEECH_TERMINAL_PROGRESS_HPP
#define CUBSIM_SPEECH_TERMINAL_PROGRESS_HPP

#include <string>

namespace cubsim::speech {

class TerminalProgress {
 public:
  TerminalProgress(std::string task, long total);
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void update(long done, const std::string& detail = "");

 private:
  std::string task_;
  long total_;
  bool enabled_;
  int last_percent_ = -1;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_TERMINAL_PROGRESS_HPP
