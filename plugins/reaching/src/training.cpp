#include "reaching/training.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace reaching {

namespace {

void check_settings(const TrainingSettings& s, size_t samples) {
  if (s.train_size < 1 || static_cast<size_t>(s.train_size) >= samples)
    throw std::invalid_argument("train_size " + std::to_string(s.train_size) +
                                " must be at least 1 and leave test samples out of " +
                                std::to_string(samples));
  if (s.iterations < 1 || !(s.learning_rate > 0) || s.momentum < 0 || s.momentum >= 1 ||
      s.hidden < 1 || s.curve_points < 1)
    throw std::invalid_argument(
        "training needs iterations >= 1, learning_rate > 0, 0 <= momentum < 1 and hidden >= 1");
}

}  // namespace

Range workspace_of(const std::vector<BabbleSample>& samples, double margin) {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = Eigen::Vector3d::Constant(-1e300);
  for (const BabbleSample& s : samples) {
    low = low.cwiseMin(s.measured);
    high = high.cwiseMax(s.measured);
  }
  const Eigen::Vector3d pad = (high - low) * margin + Eigen::Vector3d::Constant(1e-3);
  return {low - pad, high + pad};
}

std::vector<double> joint_rmse(const ReachingModel& model,
                               const std::vector<BabbleSample>& samples) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(model.net().output_size());
  for (const BabbleSample& s : samples) {
    const Eigen::VectorXd error =
        model.normalised_joints_for(s.measured) - model.joints().normalise(s.joints);
    sum += error.cwiseAbs2();
  }
  std::vector<double> out;
  for (Eigen::Index j = 0; j < sum.size(); ++j)
    out.push_back(std::sqrt(sum[j] / static_cast<double>(std::max<size_t>(1, samples.size()))));
  return out;
}

double normalised_rmse(const ReachingModel& model, const std::vector<BabbleSample>& samples) {
  double sum = 0;
  for (double r : joint_rmse(model, samples)) sum += r * r;
  return std::sqrt(sum / model.net().output_size());
}

TrainingResult train_reaching(const std::vector<BabbleSample>& samples, const Range& joint_limits,
                              const std::vector<std::string>& motors,
                              const TrainingSettings& settings,
                              const std::function<void(long)>& progress) {
  check_settings(settings, samples.size());
  const auto started = std::chrono::steady_clock::now();
  const std::vector<BabbleSample> train(samples.begin(), samples.begin() + settings.train_size);
  const std::vector<BabbleSample> test(samples.begin() + settings.train_size, samples.end());

  cubsim::nn::Rng rng(settings.seed);
  const int joints = static_cast<int>(joint_limits.low.size());
  cubsim::nn::Mlp net({3, settings.hidden, joints}, cubsim::nn::Activation::Sigmoid,
                      cubsim::nn::Activation::Sigmoid, rng);
  ReachingModel model(std::move(net), workspace_of(train), joint_limits, motors);

  std::vector<Eigen::VectorXd> inputs, targets;
  for (const BabbleSample& s : train) {
    inputs.push_back(model.workspace().normalise(s.measured));
    targets.push_back(model.joints().normalise(s.joints));
  }
  std::vector<size_t> order(train.size());
  std::iota(order.begin(), order.end(), 0);

  TrainingResult result{model, {}, 0, 0, {}, 0};
  const long every = std::max<long>(1, settings.iterations / settings.curve_points);
  for (long iteration = 1; iteration <= settings.iterations; ++iteration) {
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t i : order)
      model.net().train(inputs[i], targets[i], settings.learning_rate, settings.momentum);
    if (iteration % every == 0 || iteration == settings.iterations) {
      result.curve.push_back(
          {iteration, normalised_rmse(model, train), normalised_rmse(model, test)});
      if (progress) progress(iteration);
    }
  }
  result.model = model;
  result.train_rmse = normalised_rmse(model, train);
  result.test_rmse = normalised_rmse(model, test);
  result.joint_test_rmse = joint_rmse(model, test);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace reaching
