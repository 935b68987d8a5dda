// What the solver was given, over a run: constraint rows by kind of row and of island, the
// iterations they got, and (solver_log="true") a CSV of it every 10 ms.
#pragma once

#include <cubsim/plugin.hpp>
#include <fstream>
#include <string>

#include "solver_islands.hpp"

namespace cubsim::ode {

class SolverLog {
 public:
  // csv_path empty: metrics only.
  explicit SolverLog(const std::string& csv_path);

  // After grouping, for one ODE step.
  void add(double sim_time, const SolverIslands& islands, const IterationCounts& iterations);
  void report(Host& host) const;

 private:
  void write_line(double sim_time, const SolverIslands& islands);

  std::ofstream csv_;
  double next_line_time_ = 0;
  uint64_t steps_ = 0, touched_steps_ = 0;
  std::array<SolverRows, kIslandKinds> sums_;
  double row_iterations_ = 0;  // sum over steps of rows x iterations: the solver's work
};

}  // namespace cubsim::ode
