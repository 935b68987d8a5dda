#include "cubsim/nn/activation.hpp"

#include <stdexcept>

namespace cubsim::nn {

Eigen::VectorXd activate(Activation f, const Eigen::VectorXd& net) {
  switch (f) {
    case Activation::Sigmoid:
      return (1.0 + (-net.array()).exp()).inverse().matrix();
    case Activation::Tanh:
      return net.array().tanh().matrix();
    case Activation::Linear:
      return net;
  }
  throw std::logic_error("unknown activation");
}

Eigen::VectorXd activation_slope(Activation f, const Eigen::VectorXd& output) {
  switch (f) {
    case Activation::Sigmoid:
      return (output.array() * (1.0 - output.array())).matrix();
    case Activation::Tanh:
      return (1.0 - output.array().square()).matrix();
    case Activation::Linear:
      return Eigen::VectorXd::Ones(output.size());
  }
  throw std::logic_error("unknown activation");
}

std::string activation_name(Activation f) {
  switch (f) {
    case Activation::Sigmoid:
      return "sigmoid";
    case Activation::Tanh:
      return "tanh";
    case Activation::Linear:
      return "linear";
  }
  return "unknown";
}

Activation activation_from_code(uint32_t code) {
  if (code > static_cast<uint32_t>(Activation::Linear))
    throw std::runtime_error("unknown activation code " + std::to_string(code));
  return static_cast<Activation>(code);
}

}  // namespace cubsim::nn
