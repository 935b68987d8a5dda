#include "solver_log.hpp"

#include <stdexcept>

namespace cubsim::ode {
namespace {

constexpr double kLinePeriod = 0.01;  // s between CSV lines

IslandKind kind(size_t k) {
  return static_cast<IslandKind>(k);
}

}  // namespace

SolverLog::SolverLog(const std::string& csv_path) {
  if (csv_path.empty()) return;
  csv_.open(csv_path);
  if (!csv_)
    throw std::runtime_error("physics_ode: cannot write the solver log '" + csv_path +
                             "'; check the output folder (--output)");
  csv_ << "t";
  for (const char* name : kIslandKindNames)
    for (const char* column : {"islands", "joint", "motor", "contact", "rolling"})
      csv_ << ',' << name << '_' << column;
  csv_ << '\n';
}

void SolverLog::add(double sim_time, const SolverIslands& islands,
                    const IterationCounts& iterations) {
  ++steps_;
  if (islands.islands(IslandKind::touched) > 0) ++touched_steps_;
  for (size_t k = 0; k < kIslandKinds; ++k) {
    sums_[k] += islands.rows(kind(k));
    row_iterations_ += islands.rows(kind(k)).total() * iterations[k];
  }
  if (csv_.is_open() && sim_time + 1e-9 >= next_line_time_) {
    write_line(sim_time, islands);
    next_line_time_ += kLinePeriod;
  }
}

void SolverLog::write_line(double sim_time, const SolverIslands& islands) {
  csv_ << sim_time;
  for (size_t k = 0; k < kIslandKinds; ++k) {
    const SolverRows& r = islands.rows(kind(k));
    csv_ << ',' << islands.islands(kind(k)) << ',' << r.joint << ',' << r.motor << ',' << r.contact
         << ',' << r.rolling;
  }
  csv_ << '\n';
}

void SolverLog::report(Host& host) const {
  const double n = steps_ ? static_cast<double>(steps_) : 1.0;
  host.report("touched_step_fraction", static_cast<double>(touched_steps_) / n);
  SolverRows all;
  for (size_t k = 0; k < kIslandKinds; ++k) {
    host.report(std::string("mean_") + kIslandKindNames[k] + "_rows", sums_[k].total() / n);
    all += sums_[k];
  }
  host.report("mean_joint_rows", all.joint / n);
  host.report("mean_motor_rows", all.motor / n);
  host.report("mean_contact_rows", all.contact / n);
  host.report("mean_rolling_rows", all.rolling / n);
  host.report("mean_row_iterations", row_iterations_ / n);
}

}  // namespace cubsim::ode
