#include "cubsim/nn/jordan.hpp"

#include <stdexcept>
#include <string>

namespace cubsim::nn {

JordanNetwork::JordanNetwork(int inputs, int hidden, int outputs, double state_decay,
                             Activation hidden_units, Activation output_units, Rng& rng,
                             double init_range)
    : core_({inputs + outputs, hidden, outputs}, hidden_units, output_units, rng, init_range),
      decay_(state_decay),
      state_(Eigen::VectorXd::Zero(outputs)) {}

JordanNetwork::JordanNetwork(Mlp core, double decay, Eigen::VectorXd state)
    : core_(std::move(core)), decay_(decay), state_(std::move(state)) {}

Eigen::VectorXd JordanNetwork::joined(const Eigen::VectorXd& input) const {
  if (input.size() != input_size())
    throw std::invalid_argument("Jordan network input has " + std::to_string(input.size()) +
                                " values, the network takes " + std::to_string(input_size()));
  Eigen::VectorXd x(input.size() + state_.size());
  x << input, state_;
  return x;
}

Eigen::VectorXd JordanNetwork::peek(const Eigen::VectorXd& input) const {
  return core_.forward(joined(input));
}

MlpTrace JordanNetwork::trace(const Eigen::VectorXd& input) const {
  return core_.trace(joined(input));
}

void JordanNetwork::advance(const Eigen::VectorXd& output) {
  if (output.size() != state_.size())
    throw std::invalid_argument("Jordan state takes " + std::to_string(state_.size()) + " outputs");
  state_ = decay_ * state_ + output;
}

Eigen::VectorXd JordanNetwork::step(const Eigen::VectorXd& input) {
  Eigen::VectorXd y = peek(input);
  advance(y);
  return y;
}

MlpGradients JordanNetwork::squared_error_gradient(const Eigen::VectorXd& input,
                                                   const Eigen::VectorXd& target) const {
  return core_.squared_error_gradient(joined(input), target);
}

double JordanNetwork::train_step(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                                 double learning_rate, double momentum) {
  const MlpTrace t = trace(input);
  const Eigen::VectorXd y = t.output();
  const double error = 0.5 * (y - target).squaredNorm();
  core_.apply(core_.backward(t, core_.squared_error_delta(y, target)).weights, learning_rate,
              momentum);
  advance(y);
  return error;
}

void JordanNetwork::reset_state() {
  state_.setZero();
}

void JordanNetwork::set_state(const Eigen::VectorXd& state) {
  if (state.size() != state_.size())
    throw std::invalid_argument("Jordan state has " + std::to_string(state_.size()) + " units");
  state_ = state;
}

void JordanNetwork::save(StateWriter& out) const {
  core_.save(out);
  out.put(decay_);
  put_vector(out, state_);
}

JordanNetwork JordanNetwork::load(StateReader& in) {
  Mlp core = Mlp::load(in);
  const double decay = in.get<double>();
  Eigen::VectorXd state = get_vector(in);
  if (core.layer_sizes().size() != 3 || state.size() != core.output_size() ||
      core.input_size() <= core.output_size())
    throw std::runtime_error("Jordan network layers do not match its state units");
  return JordanNetwork(std::move(core), decay, std::move(state));
}

}  // namespace cubsim::nn
