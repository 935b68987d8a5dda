#include "cubsim/nn/som.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cubsim::nn {

namespace {
Eigen::MatrixXd grid_coordinates(int rows, int cols) {
  Eigen::MatrixXd grid(rows * cols, 2);
  for (int j = 0; j < rows * cols; ++j) grid.row(j) << j / cols, j % cols;
  return grid;
}
}  // namespace

SelfOrganisingMap::SelfOrganisingMap(int rows, int cols, int inputs, SomSchedule schedule, Rng& rng,
                                     double init_low, double init_high)
    : rows_(rows), cols_(cols), schedule_(schedule) {
  if (rows < 1 || cols < 1 || inputs < 1)
    throw std::invalid_argument("a SOM needs at least one neuron and one input");
  if (schedule.sigma0 <= 0 || schedule.tau1 <= 0 || schedule.eta0 <= 0 || schedule.tau2 <= 0)
    throw std::invalid_argument("SOM width, rate and time constants must be positive");
  weights_ = uniform_matrix(rng, rows * cols, inputs, init_low, init_high);
  grid_ = grid_coordinates(rows, cols);
}

void SelfOrganisingMap::check_input(const Eigen::VectorXd& input) const {
  if (input.size() != weights_.cols())
    throw std::invalid_argument("SOM input has " + std::to_string(input.size()) +
                                " values, the map takes " + std::to_string(weights_.cols()));
}

Eigen::VectorXd SelfOrganisingMap::distances(const Eigen::VectorXd& input) const {
  check_input(input);
  return (weights_.rowwise() - input.transpose()).rowwise().norm();
}

int SelfOrganisingMap::winner(const Eigen::VectorXd& input) const {
  Eigen::Index best = 0;
  distances(input).minCoeff(&best);
  return static_cast<int>(best);
}

double SelfOrganisingMap::width() const {
  return schedule_.sigma0 * std::exp(-static_cast<double>(steps_) / schedule_.tau1);
}

double SelfOrganisingMap::learning_rate() const {
  return schedule_.eta0 * std::exp(-static_cast<double>(steps_) / schedule_.tau2);
}

int SelfOrganisingMap::train(const Eigen::VectorXd& input) {
  const int i = winner(input);
  const double sigma = width();
  const Eigen::VectorXd lateral_sq = (grid_.rowwise() - grid_.row(i)).rowwise().squaredNorm();
  const Eigen::VectorXd h = (-lateral_sq.array() / (2.0 * sigma * sigma)).exp().matrix();
  const Eigen::MatrixXd pull = (-(weights_.rowwise() - input.transpose()));
  weights_ += learning_rate() * (pull.array().colwise() * h.array()).matrix();
  ++steps_;
  return i;
}

void SelfOrganisingMap::save(StateWriter& out) const {
  out.put(static_cast<int32_t>(rows_));
  out.put(static_cast<int32_t>(cols_));
  out.put(schedule_);
  put_matrix(out, weights_);
  out.put(static_cast<int64_t>(steps_));
}

SelfOrganisingMap SelfOrganisingMap::load(StateReader& in) {
  SelfOrganisingMap m;
  m.rows_ = in.get<int32_t>();
  m.cols_ = in.get<int32_t>();
  m.schedule_ = in.get<SomSchedule>();
  m.weights_ = get_matrix(in);
  m.steps_ = in.get<int64_t>();
  if (m.rows_ < 1 || m.cols_ < 1 || m.weights_.rows() != m.rows_ * m.cols_ || m.steps_ < 0)
    throw std::runtime_error("SOM grid does not match its weights");
  m.grid_ = grid_coordinates(m.rows_, m.cols_);
  return m;
}

}  // namespace cubsim::nn
