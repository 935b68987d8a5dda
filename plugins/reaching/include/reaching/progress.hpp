// A one-line progress report for babbling and training, drawn only when standard error is a
// terminal: logs, tests and batch runs stay quiet.
#ifndef REACHING_PROGRESS_HPP
#define REACHING_PROGRESS_HPP

#include <string>

namespace reaching {

class Progress {
 public:
  Progress(std::string task, long total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void update(long done);

 private:
  std::string task_;
  long total_;
  bool enabled_;
  int last_percent_ = -1;
};

}  // namespace reaching

#endif  // REACHING_PROGRESS_HPP
