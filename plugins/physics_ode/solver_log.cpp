#include "solver_log.hpp"

#include <stdexcept>

namespace cubsim::ode {
namespace {

constexpr double kLinePeriod = 0.01;  // s between CSV lines

void write_rows(std::ofstream& out, const SolverRows& rows) {
  out << ',' << rows.joint << ',' << rows.motor << ',' << rows.contact << ',' << rows.rolling;
}

}  // namespace

SolverLog::SolverLog(const std::string& csv_path) : csv_path_(csv_path) {
  if (csv_path.empty()) return;
  csv_.open(csv_path);
  if (!csv_)
    throw std::runtime_error("physics_ode: cannot write the solver log '" + csv_path +
                             "'; check the output folder (--output)");
  csv_ << "t,islands,touched_islands,touched_joint,touched_motor,touched_contact,touched_rolling,"
          "untouched_joint,untouched_motor,untouched_contact,untouched_rolling\n";
}

void SolverLog::add(double sim_time, const SolverIslands& islands, int touched_iterations,
                    int untouched_iterations) {
  ++steps_;
  if (islands.touched_islands() > 0) ++touched_steps_;
  touched_sum_ += islands.touched_rows();
  untouched_sum_ += islands.untouched_rows();
  row_iterations_ += islands.touched_rows().total() * touched_iterations +
                     islands.untouched_rows().total() * untouched_iterations;
  if (csv_.is_open() && sim_time + 1e-9 >= next_line_time_) {
    write_line(sim_time, islands);
    next_line_time_ += kLinePeriod;
  }
}

void SolverLog::write_line(double sim_time, const SolverIslands& islands) {
  csv_ << sim_time << ',' << islands.islands() << ',' << islands.touched_islands();
  write_rows(csv_, islands.touched_rows());
  write_rows(csv_, islands.untouched_rows());
  csv_ << '\n';
}

void SolverLog::report(Host& host) const {
  const double n = steps_ ? static_cast<double>(steps_) : 1.0;
  host.report("touched_step_fraction", static_cast<double>(touched_steps_) / n);
  host.report("mean_touched_rows", touched_sum_.total() / n);
  host.report("mean_untouched_rows", untouched_sum_.total() / n);
  host.report("mean_joint_rows", (touched_sum_.joint + untouched_sum_.joint) / n);
  host.report("mean_motor_rows", (touched_sum_.motor + untouched_sum_.motor) / n);
  host.report("mean_contact_rows", (touched_sum_.contact + untouched_sum_.contact) / n);
  host.report("mean_rolling_rows", (touched_sum_.rolling + untouched_sum_.rolling) / n);
  host.report("mean_row_iterations", row_iterations_ / n);
}

}  // namespace cubsim::ode
