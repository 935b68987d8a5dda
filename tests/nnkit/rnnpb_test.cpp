#include "cubsim/nn/rnnpb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gradient_check.hpp"

using namespace cubsim::nn;

namespace {

// Three distinct periodic 2-D patterns: a slow circle, a fast figure of eight and a sawtooth.
double pattern(int kind, int feature, double t) {
  const double pi = std::numbers::pi;
  switch (kind) {
    case 0:
      return 0.5 + 0.35 * (feature == 0 ? std::sin(2 * pi * t / 8) : std::cos(2 * pi * t / 8));
    case 1:
      return 0.5 + 0.35 * (feature == 0 ? std::sin(2 * pi * t / 4) : std::sin(4 * pi * t / 4));
    default: {
      const double phase = std::fmod(t, 6.0) / 6.0;
      return feature == 0 ? 0.15 + 0.7 * phase : 0.85 - 0.7 * phase;
    }
  }
}

Sequence periodic(int kind, int steps, double start, double noise, Rng& rng) {
  Sequence s(steps, 2);
  for (int t = 0; t < steps; ++t)
    for (int f = 0; f < 2; ++f) s(t, f) = pattern(kind, f, start + t) + noise * normal(rng);
  return s;
}

}  // namespace

TEST(Rnnpb, BackpropagationThroughTimeMatchesFiniteDifferences) {
  Rng rng(4);
  Rnnpb net({.features = 2, .context = 3, .parametric_biases = 2, .hidden = 5}, rng, 1.0);
  const Sequence s = periodic(0, 7, 0, 0.0, rng);
  const Eigen::Vector2d pb(0.3, 0.8);
  const RnnpbGradient g = net.gradient(s, pb);
  auto loss = [&] { return net.gradient(s, pb).loss; };
  EXPECT_LT(worst_relative_gradient_error(net.cell().weights(), g.weights, loss), 1e-5);

  std::vector<Eigen::MatrixXd> pb_parameter{pb};
  const double pb_error = worst_relative_gradient_error(
      pb_parameter, {g.pb}, [&] { return net.gradient(s, pb_parameter[0]).loss; });
  EXPECT_LT(pb_error, 1e-5);
}

TEST(Rnnpb, LearnsThreePeriodicSequencesAndRecognisesNoisyFreshInstances) {
  Rng rng(2024);
  Rnnpb net({.features = 2, .context = 4, .parametric_biases = 2, .hidden = 14}, rng, 0.5);
  std::vector<Sequence> training;
  for (int kind = 0; kind < 3; ++kind) training.push_back(periodic(kind, 25, 0, 0.0, rng));
  double error = 1;
  for (int epoch = 0; epoch < 6000; ++epoch)
    error = net.train_epoch(training, {.learning_rate = 0.4, .momentum = 0.9, .pb_rate = 2.0});
  EXPECT_LT(error, 2e-3);

  // Learned PBs must differ, or recognition would be meaningless.
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      EXPECT_GT((net.training_pb(a) - net.training_pb(b)).norm(), 0.1);

  for (int trial = 0; trial < 3; ++trial) {
    for (int kind = 0; kind < 3; ++kind) {
      // A fresh instance: new noise, and it starts elsewhere in the period.
      const Sequence fresh = periodic(kind, 25, trial, 0.03, rng);
      const Eigen::VectorXd pb = net.recognise(fresh, 300, 2.0);
      EXPECT_EQ(net.nearest_training_sequence(pb), kind) << "trial " << trial;
    }
  }
}

TEST(Rnnpb, ClosedLoopGenerationReproducesALearnedPattern) {
  Rng rng(77);
  Rnnpb net({.features = 2, .context = 4, .parametric_biases = 2, .hidden = 12}, rng, 0.5);
  const std::vector<Sequence> training{periodic(0, 17, 0, 0.0, rng), periodic(2, 17, 0, 0.0, rng)};
  for (int epoch = 0; epoch < 5000; ++epoch)
    net.train_epoch(training, {.learning_rate = 0.4, .momentum = 0.9, .pb_rate = 2.0});
  for (int s = 0; s < 2; ++s) {
    const Sequence generated = net.generate(training[s].row(0).transpose(), net.training_pb(s), 17);
    EXPECT_LT((generated - training[s]).cwiseAbs().maxCoeff(), 0.1) << "sequence " << s;
  }
}
