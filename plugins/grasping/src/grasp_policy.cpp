#include "grasping/grasp_policy.hpp"

#include <algorithm>
#include <cubsim/nn/arp.hpp>
#include <stdexcept>

#include "grasping/hand_layout.hpp"

namespace grasping {

namespace nn = cubsim::nn;

namespace {
constexpr int kHiddenUnits = 5;  // the thesis's choice after preliminary experiments
// The state units are exactly the previous outputs (Figure 46), so they do not decay into
// a running sum.
constexpr double kStateDecay = 0.0;
}  // namespace

GraspPolicy::GraspPolicy(nn::Rng& rng)
    : network_(kTouchSensors, kHiddenUnits, kFingerMotors, kStateDecay, nn::Activation::Sigmoid,
               nn::Activation::Sigmoid, rng) {}

GraspPolicy::GraspPolicy(nn::JordanNetwork network, long attempts, double baseline)
    : network_(std::move(network)), attempts_trained_(attempts), baseline_(baseline) {}

void GraspPolicy::begin_attempt() {
  network_.reset_state();
  episode_.clear();
}

Eigen::VectorXd GraspPolicy::act(const Eigen::VectorXd& touch, bool exploring, double exploration,
                                 nn::Rng& rng) {
  if (touch.size() != kTouchSensors)
    throw std::invalid_argument("the grasping network takes 6 touch flags, got " +
                                std::to_string(touch.size()));
  Eigen::VectorXd input(touch.size() + network_.state().size());
  input << touch, network_.state();
  Eigen::VectorXd action = network_.core().forward(input);
  if (exploring) {
    action = nn::sample_gaussian(action, exploration, rng);
    episode_.push_back({std::move(input), action, exploration});
  }
  const Eigen::VectorXd clamped = action.cwiseMax(0.0).cwiseMin(1.0);
  // The state units see the posture actually commanded.
  network_.advance(clamped);
  return clamped;
}

double GraspPolicy::exploration(const LearningSettings& settings) const {
  return std::max(settings.min_exploration, settings.exploration * (1.0 - baseline_));
}

bool GraspPolicy::learn(double reward, const LearningSettings& settings) {
  if (episode_.empty()) return false;
  if (!(reward >= 0.0 && reward <= 1.0))
    throw std::invalid_argument("a grasp reward must lie in [0, 1], got " + std::to_string(reward));
  const double success = is_success(reward, settings) ? 1.0 : 0.0;
  baseline_ += settings.baseline_rate * (reward - baseline_);
  for (int pass = 0; pass < settings.passes; ++pass) update(success, settings);
  episode_.clear();
  ++attempts_trained_;
  return true;
}

bool GraspPolicy::is_success(double reward, const LearningSettings& settings) const {
  return reward >= 1.0 || (reward > baseline_ && reward >= settings.success_reward);
}

void GraspPolicy::update(double success, const LearningSettings& settings) {
  nn::Mlp& core = network_.core();
  // The whole episode is scored at its end: accumulate every step's A_R-P gradient first.
  std::vector<Eigen::MatrixXd> total;
  for (const Step& s : episode_) {
    const nn::MlpTrace trace = core.trace(s.input);
    // The step is measured against the initial exploration sd, not the step's own: A_R-P's
    // (action - mean) / sd has unit size whatever the sd, so with a shrunken sd ten passes
    // would carry the mean past the action taken and a holding closure would wander off.
    const Eigen::VectorXd delta = nn::arp_continuous_delta(
        trace.output(), s.action, settings.exploration, success, settings.penalty_factor);
    const nn::MlpGradients g = core.backward(trace, delta);
    if (total.empty())
      total = g.weights;
    else
      for (size_t l = 0; l < total.size(); ++l) total[l] += g.weights[l];
  }
  const double per_step = settings.learning_rate / static_cast<double>(episode_.size());
  core.apply(total, per_step, 0.0);
}

void GraspPolicy::save(cubsim::StateWriter& out) const {
  out.put(static_cast<int64_t>(attempts_trained_));
  out.put(baseline_);
  network_.save(out);
}

GraspPolicy GraspPolicy::load(cubsim::StateReader& in) {
  const auto attempts = static_cast<long>(in.get<int64_t>());
  const double baseline = in.get<double>();
  nn::JordanNetwork network = nn::JordanNetwork::load(in);
  if (network.input_size() != kTouchSensors || network.output_size() != kFingerMotors)
    throw std::runtime_error("the network has " + std::to_string(network.input_size()) +
                             " inputs and " + std::to_string(network.output_size()) +
                             " outputs, not 6 and 8");
  return GraspPolicy(std::move(network), attempts, baseline);
}

}  // namespace grasping
