// Recurrent neural network with parametric biases (RNNPB, Tani 2003).
//
// A Jordan/Elman-style cell maps [x(t), c(t), pb] to [x(t+1) predicted, c(t+1)], all units
// sigmoid. Learning is back-propagation through time over whole sequences: the weights are
// shared by all sequences, while each training sequence owns its PB vector, which is learned
// with its own rate. Recognition infers the PB of a new sequence with the weights fixed;
// generation runs the cell in closed loop from a first value and a PB.
//
// PB values are kept as sigmoid(u) of an internal value u, as Tani does, so they stay in (0, 1).
// Sequences are matrices with one row per time step; values should lie in [0, 1].
#ifndef CUBSIM_NN_RNNPB_HPP
#define CUBSIM_NN_RNNPB_HPP

#include <vector>

#include "cubsim/nn/mlp.hpp"

namespace cubsim::nn {

using Sequence = Eigen::MatrixXd;  // rows: time steps, columns: features

struct RnnpbShape {
  int features = 1;
  int context = 4;
  int parametric_biases = 2;
  int hidden = 10;
};

struct RnnpbRates {
  double learning_rate = 0.1;
  double momentum = 0.9;
  double pb_rate = 0.5;  // per step of the sequence: the PB step is averaged over time
};

// Loss and gradients of one sequence (0.5 * summed squared prediction error).
struct RnnpbGradient {
  double loss = 0;
  std::vector<Eigen::MatrixXd> weights;
  Eigen::VectorXd pb;  // dLoss/dpb
};

class Rnnpb {
 public:
  static constexpr const char* kKind = "nn.rnnpb";
  static constexpr uint32_t kVersion = 1;

  Rnnpb(RnnpbShape shape, Rng& rng, double init_range = 0.5);

  // One batch epoch over the training set: every sequence's PB moves, then the weights move
  // with the summed gradient. The first call gives each sequence a PB of 0.5. Returns the mean
  // squared prediction error per predicted value.
  double train_epoch(const std::vector<Sequence>& sequences, const RnnpbRates& rates);

  RnnpbGradient gradient(const Sequence& sequence, const Eigen::VectorXd& pb) const;
  double prediction_error(const Sequence& sequence, const Eigen::VectorXd& pb) const;
  // The PB that best explains `sequence`, weights fixed, by gradient descent from 0.5.
  Eigen::VectorXd recognise(const Sequence& sequence, int iterations, double pb_rate) const;
  // The index of the training sequence whose learned PB is nearest to `pb`.
  int nearest_training_sequence(const Eigen::VectorXd& pb) const;
  // Closed loop: each prediction becomes the next input. Returns `steps` rows, `first` first.
  Sequence generate(const Eigen::VectorXd& first, const Eigen::VectorXd& pb, int steps) const;

  const RnnpbShape& shape() const { return shape_; }
  int training_sequences() const { return static_cast<int>(pb_internal_.size()); }
  Eigen::VectorXd training_pb(int sequence) const;
  Mlp& cell() { return cell_; }
  const Mlp& cell() const { return cell_; }

  void save(StateWriter& out) const;
  static Rnnpb load(StateReader& in);

 private:
  Rnnpb(RnnpbShape shape, Mlp cell, std::vector<Eigen::VectorXd> pb_internal);
  void check_sequence(const Sequence& sequence) const;
  Eigen::VectorXd cell_input(const Eigen::VectorXd& x, const Eigen::VectorXd& context,
                             const Eigen::VectorXd& pb) const;

  RnnpbShape shape_;
  Mlp cell_;
  std::vector<Eigen::VectorXd> pb_internal_;  // u, with pb = sigmoid(u)
};

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_RNNPB_HPP
