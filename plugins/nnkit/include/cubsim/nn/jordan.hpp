// Jordan network (Jordan 1986): the outputs are fed back into state units, one per output,
// which also keep a decaying memory of themselves: s(t+1) = decay * s(t) + y(t).
// The hidden and output layers see [input, state]. Learning treats the state as one more
// input at each step (Jordan's scheme), so every step is an ordinary back-propagation step.
#ifndef CUBSIM_NN_JORDAN_HPP
#define CUBSIM_NN_JORDAN_HPP

#include "cubsim/nn/mlp.hpp"

namespace cubsim::nn {

class JordanNetwork {
 public:
  static constexpr const char* kKind = "nn.jordan";
  static constexpr uint32_t kVersion = 1;

  JordanNetwork(int inputs, int hidden, int outputs, double state_decay, Activation hidden_units,
                Activation output_units, Rng& rng, double init_range = 0.5);

  // The output for this input and the current state; the state does not move.
  Eigen::VectorXd peek(const Eigen::VectorXd& input) const;
  // The output for this input, then the state takes it in.
  Eigen::VectorXd step(const Eigen::VectorXd& input);
  // A supervised step: back-propagate the squared error, then advance the state with the
  // output the network gave. Returns the squared error before the update.
  double train_step(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                    double learning_rate, double momentum);

  // For other learning rules (e.g. A_R-P): the forward pass at the current state, and the
  // state update once the caller has decided what the outputs were.
  MlpTrace trace(const Eigen::VectorXd& input) const;
  void advance(const Eigen::VectorXd& output);
  MlpGradients squared_error_gradient(const Eigen::VectorXd& input,
                                      const Eigen::VectorXd& target) const;

  void reset_state();
  const Eigen::VectorXd& state() const { return state_; }
  void set_state(const Eigen::VectorXd& state);
  double state_decay() const { return decay_; }
  Mlp& core() { return core_; }
  const Mlp& core() const { return core_; }
  int input_size() const { return core_.input_size() - core_.output_size(); }
  int output_size() const { return core_.output_size(); }

  void save(StateWriter& out) const;
  static JordanNetwork load(StateReader& in);

 private:
  JordanNetwork(Mlp core, double decay, Eigen::VectorXd state);
  Eigen::VectorXd joined(const Eigen::VectorXd& input) const;

  Mlp core_;
  double decay_;
  Eigen::VectorXd state_;
};

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_JORDAN_HPP
