// Multilayer perceptron trained by back-propagation with momentum (Rumelhart et al. 1986).
//
// Layer l maps a[l] to a[l+1] = f(W[l] * [a[l]; 1]): every weight matrix carries its bias in
// its last column. Hidden layers share one activation; the output layer has its own.
#ifndef CUBSIM_NN_MLP_HPP
#define CUBSIM_NN_MLP_HPP

#include <Eigen/Dense>
#include <vector>

#include "cubsim/nn/activation.hpp"
#include "cubsim/nn/random.hpp"
#include "cubsim/nn/serialize.hpp"

namespace cubsim::nn {

// The activations of one forward pass, input first, kept for the backward pass.
struct MlpTrace {
  std::vector<Eigen::VectorXd> activations;
  const Eigen::VectorXd& output() const { return activations.back(); }
};

// dLoss/dW for every layer, and dLoss/dinput (what recurrent networks pass back in time).
struct MlpGradients {
  std::vector<Eigen::MatrixXd> weights;
  Eigen::VectorXd input;
};

class Mlp {
 public:
  static constexpr const char* kKind = "nn.mlp";
  static constexpr uint32_t kVersion = 1;

  // layer_sizes: input, hidden..., output (at least two). Weights start uniform in
  // [-init_range, init_range].
  Mlp(std::vector<int> layer_sizes, Activation hidden, Activation output, Rng& rng,
      double init_range = 0.5);

  Eigen::VectorXd forward(const Eigen::VectorXd& input) const;
  MlpTrace trace(const Eigen::VectorXd& input) const;
  // output_delta: dLoss/d(net input of the output units).
  MlpGradients backward(const MlpTrace& trace, const Eigen::VectorXd& output_delta) const;
  // Gradient of the squared error 0.5 * |output - target|^2.
  MlpGradients squared_error_gradient(const Eigen::VectorXd& input,
                                      const Eigen::VectorXd& target) const;
  // Delta of the squared error at the output units' net input.
  Eigen::VectorXd squared_error_delta(const Eigen::VectorXd& output,
                                      const Eigen::VectorXd& target) const;

  // Gradient descent with momentum: v = momentum * v - rate * g; W += v.
  void apply(const std::vector<Eigen::MatrixXd>& weight_gradients, double learning_rate,
             double momentum);
  // One on-line step on one sample; returns the squared error before the step.
  double train(const Eigen::VectorXd& input, const Eigen::VectorXd& target, double learning_rate,
               double momentum);

  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  const std::vector<int>& layer_sizes() const { return sizes_; }
  Activation output_activation() const { return output_; }
  std::vector<Eigen::MatrixXd>& weights() { return weights_; }
  const std::vector<Eigen::MatrixXd>& weights() const { return weights_; }

  void save(StateWriter& out) const;
  static Mlp load(StateReader& in);

 private:
  Mlp() = default;
  Activation layer_activation(size_t layer) const;

  std::vector<int> sizes_;
  Activation hidden_ = Activation::Sigmoid;
  Activation output_ = Activation::Sigmoid;
  std::vector<Eigen::MatrixXd> weights_;
  std::vector<Eigen::MatrixXd> velocity_;
};

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_MLP_HPP
