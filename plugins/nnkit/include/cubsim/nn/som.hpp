// Kohonen self-organising map on a rectangular grid (thesis section 3, equations 3–8):
//   winner        i(x) = argmin_j |x - w_j|                         (3)
//   neighbourhood h_ji(n) = exp(-d_ji^2 / (2 sigma(n)^2))          (4, 6)
//   width         sigma(n) = sigma0 * exp(-n / tau1)               (5)
//   adaptation    w_j(n+1) = w_j(n) + eta(n) h_ji(n) (x - w_j(n))  (7)
//   rate          eta(n) = eta0 * exp(-n / tau2)                    (8)
// d_ji is the distance between neurons j and i on the grid (in grid cells).
#ifndef CUBSIM_NN_SOM_HPP
#define CUBSIM_NN_SOM_HPP

#include <Eigen/Dense>

#include "cubsim/nn/random.hpp"
#include "cubsim/nn/serialize.hpp"

namespace cubsim::nn {

struct SomSchedule {
  double sigma0 = 3.0;   // initial neighbourhood width, in grid cells
  double tau1 = 1000.0;  // its time constant, in training steps
  double eta0 = 0.1;     // initial learning rate
  double tau2 = 1000.0;  // its time constant
};

class SelfOrganisingMap {
 public:
  static constexpr const char* kKind = "nn.som";
  static constexpr uint32_t kVersion = 1;

  // Weights start uniform in [init_low, init_high).
  SelfOrganisingMap(int rows, int cols, int inputs, SomSchedule schedule, Rng& rng,
                    double init_low = 0.0, double init_high = 1.0);

  int winner(const Eigen::VectorXd& input) const;
  // Distance of the input to every neuron's weights (the map's response).
  Eigen::VectorXd distances(const Eigen::VectorXd& input) const;
  // One adaptation step at the map's own step counter n, then n advances. Returns the winner.
  int train(const Eigen::VectorXd& input);

  double width() const;          // sigma(n)
  double learning_rate() const;  // eta(n)
  long long steps() const { return steps_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int neurons() const { return rows_ * cols_; }
  int row_of(int neuron) const { return neuron / cols_; }
  int col_of(int neuron) const { return neuron % cols_; }
  // One row per neuron (index = row * cols + col).
  const Eigen::MatrixXd& weights() const { return weights_; }

  void save(StateWriter& out) const;
  static SelfOrganisingMap load(StateReader& in);

 private:
  SelfOrganisingMap() = default;
  void check_input(const Eigen::VectorXd& input) const;

  int rows_ = 0, cols_ = 0;
  SomSchedule schedule_;
  Eigen::MatrixXd weights_;
  Eigen::MatrixXd grid_;  // neuron grid coordinates (row, col)
  long long steps_ = 0;
};

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_SOM_HPP
