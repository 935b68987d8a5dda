// The reaching network learns the arm's inverse kinematics from babbling samples.
#include "reaching/training.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "arm_kinematics.hpp"
#include "reaching/arm.hpp"
#include "reaching/babbling_plan.hpp"

namespace {

using namespace reaching;

std::vector<BabbleSample> babble(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<BabbleSample> samples;
  for (const auto& q : babbling_postures(default_babbling_box(), count, [&] { return u(rng); })) {
    const Eigen::Vector3d p = right_hand_point(q);
    samples.push_back({p, p, q});
  }
  std::shuffle(samples.begin(), samples.end(), rng);  // train and test from the same spread
  return samples;
}

std::vector<std::string> motors() {
  const Arm arm = make_arm("right");
  return {arm.motors.begin(), arm.motors.end()};
}

TEST(ReachingTraining, QuickDatasetMeetsTheThesisRmse) {
  const auto samples = babble(1200, 3);
  TrainingSettings s;
  s.train_size = 600;
  s.iterations = 400;
  s.curve_points = 10;
  const TrainingResult r = train_reaching(samples, right_arm_limits(), motors(), s);
  EXPECT_LT(r.test_rmse, 0.182) << "thesis Table 15: 0.182";
  // In this narrow box even the joints' mean is not far off; the network must do much better.
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(5);
  for (int i = 0; i < 600; ++i) mean += right_arm_limits().normalise(samples[i].joints) / 600;
  double sum = 0;
  for (size_t i = 600; i < samples.size(); ++i)
    sum += (right_arm_limits().normalise(samples[i].joints) - mean).squaredNorm();
  const double mean_rmse = std::sqrt(sum / (5.0 * (samples.size() - 600)));
  EXPECT_LT(r.test_rmse, 0.6 * mean_rmse) << "predicting the mean posture gives " << mean_rmse;
  ASSERT_EQ(r.curve.size(), 10u);
  EXPECT_LT(r.curve.back().test_rmse, r.curve.front().test_rmse) << "the error must fall";
}

TEST(ReachingTraining, ReachedPointsLieNearTheTargets) {
  const auto samples = babble(1200, 4);
  TrainingSettings s;
  s.train_size = 600;
  s.iterations = 400;
  const TrainingResult r = train_reaching(samples, right_arm_limits(), motors(), s);
  std::vector<double> errors;
  for (size_t i = 600; i < samples.size(); ++i)
    errors.push_back(
        (right_hand_point(r.model.joints_for(samples[i].measured)) - samples[i].ground_truth)
            .norm());
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.03) << "median distance from the target, m";
}

TEST(ReachingTraining, ResumingKeepsWhatWasLearnt) {
  const auto samples = babble(600, 6);
  TrainingSettings s;
  s.train_size = 300;
  s.iterations = 300;
  const TrainingResult first = train_reaching(samples, right_arm_limits(), motors(), s);
  s.iterations = 1;
  s.learning_rate = 1e-9;  // one step that changes nothing: what remains is the starting point
  const TrainingResult fresh = train_reaching(samples, right_arm_limits(), motors(), s);
  const TrainingResult resumed =
      train_reaching(samples, right_arm_limits(), motors(), s, {}, &first.model);
  EXPECT_NEAR(resumed.test_rmse, first.test_rmse, 1e-6);
  EXPECT_GT(fresh.test_rmse, 1.5 * first.test_rmse);
}

TEST(ReachingTraining, RefusesSettingsThatCannotTrain) {
  const auto samples = babble(20, 5);
  TrainingSettings s;
  s.train_size = 20;  // nothing left to test
  EXPECT_THROW(train_reaching(samples, right_arm_limits(), motors(), s), std::invalid_argument);
  s.train_size = 10;
  s.learning_rate = 0;
  EXPECT_THROW(train_reaching(samples, right_arm_limits(), motors(), s), std::invalid_argument);
}

TEST(ReachingTraining, BabblingPostureOrderKeepsEveryPostureInTheBox) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  const Range box = default_babbling_box();
  const auto postures = babbling_postures(box, 300, [&] { return u(rng); });
  ASSERT_EQ(postures.size(), 300u);
  double path = 0;
  for (size_t i = 0; i < postures.size(); ++i) {
    EXPECT_TRUE((postures[i].array() >= box.low.array()).all());
    EXPECT_TRUE((postures[i].array() <= box.high.array()).all());
    if (i) path += (box.normalise(postures[i]) - box.normalise(postures[i - 1])).norm();
  }
  // Random order would average about 0.9 per move in the unit box.
  EXPECT_LT(path / 299, 0.45);
}

TEST(ReachingTraining, BabblingBoxMustStayInsideTheLimits) {
  Range box = default_babbling_box();
  box.high[3] = 120;  // elbow beyond 106 deg
  const Arm arm = make_arm("right");
  EXPECT_THROW(check_babbling_box(box, right_arm_limits(), arm.motors), std::invalid_argument);
  EXPECT_NO_THROW(check_babbling_box(default_babbling_box(), right_arm_limits(), arm.motors));
}

}  // namespace
