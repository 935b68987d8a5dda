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

Range right_arm_limits() {
  Range r{Eigen::VectorXd(5), Eigen::VectorXd(5)};
  r.low << -95, 0, -37, 15.5, -90;
  r.high << 10, 160.8, 80, 106, 90;
  return r;
}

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
