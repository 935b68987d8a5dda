#include "speech/mixed_feedback.hpp"

#include <cmath>

namespace cubsim::speech {
namespace {

constexpr double kInitialContext = 0.5;  // as the kit's Rnnpb

Eigen::VectorXd cell_input(const Eigen::VectorXd& x, const Eigen::VectorXd& context,
                           const Eigen::VectorXd& pb) {
  Eigen::VectorXd in(x.size() + context.size() + pb.size());
  in << x, context, pb;
  return in;
}

}  // namespace

nn::RnnpbGradient mixed_feedback_gradient(const nn::Rnnpb& net, const nn::Sequence& sequence,
                                          const Eigen::VectorXd& pb, double feedback) {
  const nn::Mlp& cell = net.cell();
  const int n = net.shape().features, m = net.shape().context;
  const Eigen::Index steps = sequence.rows() - 1;
  std::vector<nn::MlpTrace> traces;
  traces.reserve(static_cast<size_t>(steps));
  nn::RnnpbGradient g;
  Eigen::VectorXd context = Eigen::VectorXd::Constant(m, kInitialContext);
  Eigen::VectorXd x = sequence.row(0).transpose();
  for (Eigen::Index t = 0; t < steps; ++t) {
    traces.push_back(cell.trace(cell_input(x, context, pb)));
    const Eigen::VectorXd& out = traces.back().output();
    g.loss += 0.5 * (out.head(n) - sequence.row(t + 1).transpose()).squaredNorm();
    context = out.tail(m);
    x = (1 - feedback) * sequence.row(t + 1).transpose() + feedback * out.head(n);
  }
  g.pb = Eigen::VectorXd::Zero(pb.size());
  for (const auto& w : cell.weights())
    g.weights.push_back(Eigen::MatrixXd::Zero(w.rows(), w.cols()));
  // From step t + 1 back to step t: dLoss/d(context out) and dLoss/d(prediction fed back).
  Eigen::VectorXd context_grad = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd fed_back_grad = Eigen::VectorXd::Zero(n);
  for (Eigen::Index t = steps; t-- > 0;) {
    const Eigen::VectorXd& out = traces[static_cast<size_t>(t)].output();
    Eigen::VectorXd out_grad(n + m);
    out_grad << out.head(n) - sequence.row(t + 1).transpose() + fed_back_grad, context_grad;
    const nn::MlpGradients step =
        cell.backward(traces[static_cast<size_t>(t)],
                      out_grad.cwiseProduct(nn::activation_slope(nn::Activation::Sigmoid, out)));
    for (size_t l = 0; l < g.weights.size(); ++l) g.weights[l] += step.weights[l];
    fed_back_grad = feedback * step.input.head(n);
    context_grad = step.input.segment(n, m);
    g.pb += step.input.tail(pb.size());
  }
  return g;
}

double mixed_feedback_error(const nn::Rnnpb& net, const nn::Sequence& sequence,
                            const Eigen::VectorXd& pb, double feedback) {
  const nn::Mlp& cell = net.cell();
  const int n = net.shape().features, m = net.shape().context;
  Eigen::VectorXd context = Eigen::VectorXd::Constant(m, kInitialContext);
  Eigen::VectorXd x = sequence.row(0).transpose();
  double loss = 0;
  for (Eigen::Index t = 0; t + 1 < sequence.rows(); ++t) {
    const Eigen::VectorXd out = cell.forward(cell_input(x, context, pb));
    loss += (out.head(n) - sequence.row(t + 1).transpose()).squaredNorm();
    context = out.tail(m);
    x = (1 - feedback) * sequence.row(t + 1).transpose() + feedback * out.head(n);
  }
  return loss / static_cast<double>((sequence.rows() - 1) * n);
}

Eigen::VectorXd infer_pb(const nn::Rnnpb& net, const nn::Sequence& sequence,
                         const Eigen::VectorXd& start, int iterations, double rate,
                         double feedback) {
  const Eigen::VectorXd clamped = start.cwiseMax(1e-6).cwiseMin(1 - 1e-6);
  Eigen::VectorXd u = (clamped.array() / (1 - clamped.array())).log().matrix();
  const double steps = static_cast<double>(sequence.rows() - 1);
  for (int i = 0; i < iterations; ++i) {
    const Eigen::VectorXd pb = nn::activate(nn::Activation::Sigmoid, u);
    const nn::RnnpbGradient g = mixed_feedback_gradient(net, sequence, pb, feedback);
    u -= rate / steps * g.pb.cwiseProduct(nn::activation_slope(nn::Activation::Sigmoid, pb));
  }
  return nn::activate(nn::Activation::Sigmoid, u);
}

}  // namespace cubsim::speech
