#include "cubsim/nn/rnnpb.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace cubsim::nn {

namespace {
constexpr double kInitialContext = 0.5;

Eigen::VectorXd sigmoid(const Eigen::VectorXd& u) {
  return activate(Activation::Sigmoid, u);
}
}  // namespace

Rnnpb::Rnnpb(RnnpbShape shape, Rng& rng, double init_range)
    : shape_(shape),
      cell_({shape.features + shape.context + shape.parametric_biases, shape.hidden,
             shape.features + shape.context},
            Activation::Sigmoid, Activation::Sigmoid, rng, init_range) {
  if (shape.context < 0 || shape.parametric_biases < 1)
    throw std::invalid_argument("an RNNPB needs at least one parametric bias unit");
}

Rnnpb::Rnnpb(RnnpbShape shape, Mlp cell, std::vector<Eigen::VectorXd> pb_internal)
    : shape_(shape), cell_(std::move(cell)), pb_internal_(std::move(pb_internal)) {}

void Rnnpb::check_sequence(const Sequence& sequence) const {
  if (sequence.cols() != shape_.features || sequence.rows() < 2)
    throw std::invalid_argument("an RNNPB sequence needs at least 2 steps of " +
                                std::to_string(shape_.features) + " features, got " +
                                std::to_string(sequence.rows()) + "x" +
                                std::to_string(sequence.cols()));
}

Eigen::VectorXd Rnnpb::cell_input(const Eigen::VectorXd& x, const Eigen::VectorXd& context,
                                  const Eigen::VectorXd& pb) const {
  Eigen::VectorXd in(shape_.features + shape_.context + shape_.parametric_biases);
  in << x, context, pb;
  return in;
}

RnnpbGradient Rnnpb::gradient(const Sequence& sequence, const Eigen::VectorXd& pb) const {
  check_sequence(sequence);
  const int n = shape_.features, m = shape_.context;
  const Eigen::Index steps = sequence.rows() - 1;
  std::vector<MlpTrace> traces;
  traces.reserve(steps);
  RnnpbGradient g;
  Eigen::VectorXd context = Eigen::VectorXd::Constant(m, kInitialContext);
  for (Eigen::Index t = 0; t < steps; ++t) {
    traces.push_back(cell_.trace(cell_input(sequence.row(t).transpose(), context, pb)));
    const Eigen::VectorXd& out = traces.back().output();
    g.loss += 0.5 * (out.head(n) - sequence.row(t + 1).transpose()).squaredNorm();
    context = out.tail(m);
  }
  g.pb = Eigen::VectorXd::Zero(shape_.parametric_biases);
  for (const auto& w : cell_.weights())
    g.weights.push_back(Eigen::MatrixXd::Zero(w.rows(), w.cols()));
  Eigen::VectorXd context_grad = Eigen::VectorXd::Zero(m);  // dLoss/dc(t+1) from the future
  for (Eigen::Index t = steps; t-- > 0;) {
    const Eigen::VectorXd& out = traces[t].output();
    Eigen::VectorXd out_grad(n + m);
    out_grad << out.head(n) - sequence.row(t + 1).transpose(), context_grad;
    const MlpGradients step = cell_.backward(
        traces[t], out_grad.cwiseProduct(activation_slope(Activation::Sigmoid, out)));
    for (size_t l = 0; l < g.weights.size(); ++l) g.weights[l] += step.weights[l];
    context_grad = step.input.segment(n, m);
    g.pb += step.input.tail(shape_.parametric_biases);
  }
  return g;
}

double Rnnpb::prediction_error(const Sequence& sequence, const Eigen::VectorXd& pb) const {
  check_sequence(sequence);
  const int n = shape_.features, m = shape_.context;
  Eigen::VectorXd context = Eigen::VectorXd::Constant(m, kInitialContext);
  double loss = 0;
  for (Eigen::Index t = 0; t + 1 < sequence.rows(); ++t) {
    const Eigen::VectorXd out = cell_.forward(cell_input(sequence.row(t).transpose(), context, pb));
    loss += (out.head(n) - sequence.row(t + 1).transpose()).squaredNorm();
    context = out.tail(m);
  }
  return loss / static_cast<double>((sequence.rows() - 1) * n);
}

double Rnnpb::train_epoch(const std::vector<Sequence>& sequences, const RnnpbRates& rates) {
  if (sequences.empty()) throw std::invalid_argument("RNNPB training needs at least one sequence");
  if (pb_internal_.empty())
    pb_internal_.assign(sequences.size(), Eigen::VectorXd::Zero(shape_.parametric_biases));
  if (pb_internal_.size() != sequences.size())
    throw std::invalid_argument("this RNNPB was trained on " + std::to_string(pb_internal_.size()) +
                                " sequences, not " + std::to_string(sequences.size()));
  std::vector<Eigen::MatrixXd> total;
  double loss = 0;
  Eigen::Index predicted = 0;
  for (size_t s = 0; s < sequences.size(); ++s) {
    const Eigen::VectorXd pb = sigmoid(pb_internal_[s]);
    const RnnpbGradient g = gradient(sequences[s], pb);
    loss += 2.0 * g.loss;
    predicted += (sequences[s].rows() - 1) * shape_.features;
    if (total.empty())
      total = g.weights;
    else
      for (size_t l = 0; l < total.size(); ++l) total[l] += g.weights[l];
    const double steps = static_cast<double>(sequences[s].rows() - 1);
    pb_internal_[s] -=
        rates.pb_rate / steps * g.pb.cwiseProduct(activation_slope(Activation::Sigmoid, pb));
  }
  for (auto& w : total) w /= static_cast<double>(sequences.size());
  cell_.apply(total, rates.learning_rate, rates.momentum);
  return loss / static_cast<double>(predicted);
}

Eigen::VectorXd Rnnpb::recognise(const Sequence& sequence, int iterations, double pb_rate) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(shape_.parametric_biases);
  const double steps = static_cast<double>(sequence.rows() - 1);
  for (int i = 0; i < iterations; ++i) {
    const Eigen::VectorXd pb = sigmoid(u);
    const RnnpbGradient g = gradient(sequence, pb);
    u -= pb_rate / steps * g.pb.cwiseProduct(activation_slope(Activation::Sigmoid, pb));
  }
  return sigmoid(u);
}

int Rnnpb::nearest_training_sequence(const Eigen::VectorXd& pb) const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int s = 0; s < training_sequences(); ++s) {
    const double d = (training_pb(s) - pb).squaredNorm();
    if (d < best_distance) best = s, best_distance = d;
  }
  return best;
}

Sequence Rnnpb::generate(const Eigen::VectorXd& first, const Eigen::VectorXd& pb, int steps) const {
  if (first.size() != shape_.features || pb.size() != shape_.parametric_biases || steps < 1)
    throw std::invalid_argument("RNNPB generation needs a first value of " +
                                std::to_string(shape_.features) + " features and a PB of " +
                                std::to_string(shape_.parametric_biases));
  Sequence out(steps, shape_.features);
  out.row(0) = first.transpose();
  Eigen::VectorXd context = Eigen::VectorXd::Constant(shape_.context, kInitialContext);
  for (int t = 1; t < steps; ++t) {
    const Eigen::VectorXd y = cell_.forward(cell_input(out.row(t - 1).transpose(), context, pb));
    out.row(t) = y.head(shape_.features).transpose();
    context = y.tail(shape_.context);
  }
  return out;
}

Eigen::VectorXd Rnnpb::training_pb(int sequence) const {
  if (sequence < 0 || sequence >= training_sequences())
    throw std::out_of_range("no training sequence " + std::to_string(sequence));
  return sigmoid(pb_internal_[sequence]);
}

void Rnnpb::save(StateWriter& out) const {
  out.put(static_cast<int32_t>(shape_.features));
  out.put(static_cast<int32_t>(shape_.context));
  out.put(static_cast<int32_t>(shape_.parametric_biases));
  out.put(static_cast<int32_t>(shape_.hidden));
  cell_.save(out);
  out.put(static_cast<uint64_t>(pb_internal_.size()));
  for (const auto& u : pb_internal_) put_vector(out, u);
}

Rnnpb Rnnpb::load(StateReader& in) {
  RnnpbShape shape;
  shape.features = in.get<int32_t>();
  shape.context = in.get<int32_t>();
  shape.parametric_biases = in.get<int32_t>();
  shape.hidden = in.get<int32_t>();
  Mlp cell = Mlp::load(in);
  const std::vector<int> expected{shape.features + shape.context + shape.parametric_biases,
                                  shape.hidden, shape.features + shape.context};
  if (cell.layer_sizes() != expected)
    throw std::runtime_error("RNNPB cell layers do not match its shape");
  const auto count = in.get<uint64_t>();
  std::vector<Eigen::VectorXd> pbs;
  for (uint64_t s = 0; s < count; ++s) {
    pbs.push_back(get_vector(in));
    if (pbs.back().size() != shape.parametric_biases)
      throw std::runtime_error("RNNPB sequence " + std::to_string(s) +
                               " has a PB of the wrong size");
  }
  return Rnnpb(shape, std::move(cell), std::move(pbs));
}

}  // namespace cubsim::nn
