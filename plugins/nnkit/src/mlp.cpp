#include "cubsim/nn/mlp.hpp"

#include <stdexcept>
#include <string>

namespace cubsim::nn {

namespace {
Eigen::VectorXd with_bias(const Eigen::VectorXd& a) {
  Eigen::VectorXd out(a.size() + 1);
  out << a, 1.0;
  return out;
}
}  // namespace

Mlp::Mlp(std::vector<int> layer_sizes, Activation hidden, Activation output, Rng& rng,
         double init_range)
    : sizes_(std::move(layer_sizes)), hidden_(hidden), output_(output) {
  if (sizes_.size() < 2)
    throw std::invalid_argument("an MLP needs at least an input and an output layer");
  for (int n : sizes_)
    if (n <= 0) throw std::invalid_argument("every MLP layer needs at least one unit");
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    weights_.push_back(uniform_matrix(rng, sizes_[l + 1], sizes_[l] + 1, -init_range, init_range));
    velocity_.push_back(Eigen::MatrixXd::Zero(sizes_[l + 1], sizes_[l] + 1));
  }
}

Activation Mlp::layer_activation(size_t layer) const {
  return layer + 1 == weights_.size() ? output_ : hidden_;
}

Eigen::VectorXd Mlp::forward(const Eigen::VectorXd& input) const {
  return trace(input).output();
}

MlpTrace Mlp::trace(const Eigen::VectorXd& input) const {
  if (input.size() != input_size())
    throw std::invalid_argument("MLP input has " + std::to_string(input.size()) +
                                " values, the network takes " + std::to_string(input_size()));
  MlpTrace t;
  t.activations.reserve(weights_.size() + 1);
  t.activations.push_back(input);
  for (size_t l = 0; l < weights_.size(); ++l)
    t.activations.push_back(
        activate(layer_activation(l), weights_[l] * with_bias(t.activations[l])));
  return t;
}

MlpGradients Mlp::backward(const MlpTrace& trace, const Eigen::VectorXd& output_delta) const {
  MlpGradients g;
  g.weights.resize(weights_.size());
  Eigen::VectorXd delta = output_delta;
  for (size_t l = weights_.size(); l-- > 0;) {
    g.weights[l] = delta * with_bias(trace.activations[l]).transpose();
    const Eigen::VectorXd upstream = weights_[l].leftCols(sizes_[l]).transpose() * delta;
    if (l == 0) {
      g.input = upstream;
    } else {
      delta =
          upstream.cwiseProduct(activation_slope(layer_activation(l - 1), trace.activations[l]));
    }
  }
  return g;
}

Eigen::VectorXd Mlp::squared_error_delta(const Eigen::VectorXd& output,
                                         const Eigen::VectorXd& target) const {
  return (output - target).cwiseProduct(activation_slope(output_, output));
}

MlpGradients Mlp::squared_error_gradient(const Eigen::VectorXd& input,
                                         const Eigen::VectorXd& target) const {
  const MlpTrace t = trace(input);
  return backward(t, squared_error_delta(t.output(), target));
}

void Mlp::apply(const std::vector<Eigen::MatrixXd>& weight_gradients, double learning_rate,
                double momentum) {
  for (size_t l = 0; l < weights_.size(); ++l) {
    velocity_[l] = momentum * velocity_[l] - learning_rate * weight_gradients[l];
    weights_[l] += velocity_[l];
  }
}

double Mlp::train(const Eigen::VectorXd& input, const Eigen::VectorXd& target, double learning_rate,
                  double momentum) {
  if (target.size() != output_size())
    throw std::invalid_argument("MLP target has " + std::to_string(target.size()) +
                                " values, the network gives " + std::to_string(output_size()));
  const MlpTrace t = trace(input);
  const double error = 0.5 * (t.output() - target).squaredNorm();
  apply(backward(t, squared_error_delta(t.output(), target)).weights, learning_rate, momentum);
  return error;
}

void Mlp::save(StateWriter& out) const {
  out.put(std::vector<int32_t>(sizes_.begin(), sizes_.end()));
  out.put(static_cast<uint32_t>(hidden_));
  out.put(static_cast<uint32_t>(output_));
  for (size_t l = 0; l < weights_.size(); ++l) {
    put_matrix(out, weights_[l]);
    put_matrix(out, velocity_[l]);
  }
}

Mlp Mlp::load(StateReader& in) {
  Mlp m;
  const std::vector<int32_t> sizes = in.get_vector<int32_t>();
  if (sizes.size() < 2) throw std::runtime_error("an MLP needs at least two layers");
  m.sizes_.assign(sizes.begin(), sizes.end());
  m.hidden_ = activation_from_code(in.get<uint32_t>());
  m.output_ = activation_from_code(in.get<uint32_t>());
  for (size_t l = 0; l + 1 < m.sizes_.size(); ++l) {
    Eigen::MatrixXd w = get_matrix(in);
    Eigen::MatrixXd v = get_matrix(in);
    if (w.rows() != m.sizes_[l + 1] || w.cols() != m.sizes_[l] + 1 || v.rows() != w.rows() ||
        v.cols() != w.cols())
      throw std::runtime_error("MLP layer " + std::to_string(l) +
                               " has weights of the wrong shape");
    m.weights_.push_back(std::move(w));
    m.velocity_.push_back(std::move(v));
  }
  return m;
}

}  // namespace cubsim::nn
