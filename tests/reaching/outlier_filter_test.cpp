// Babbling samples seen at the wrong place are found from the others alone.
#include "reaching/outlier_filter.hpp"

#include <gtest/gtest.h>

#include <random>

#include "arm_kinematics.hpp"
#include "reaching/babbling_plan.hpp"

namespace {

using namespace reaching;

TEST(ReachingOutlierFilter, DropsMostSamplesSeenFarFromTheHandAndKeepsTheRest) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.006);  // vision's scatter, m per axis
  std::vector<BabbleSample> samples;
  std::vector<bool> wrong;
  for (const auto& q : babbling_postures(default_babbling_box(), 600, [&] { return u(rng); })) {
    const Eigen::Vector3d truth = right_hand_point(q);
    Eigen::Vector3d seen = truth + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const bool outlier = u(rng) < 0.1;  // a match 7 cm away, as on the fingers or the wrist
    if (outlier) seen += 0.07 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)).normalized();
    samples.push_back({seen, truth, q});
    wrong.push_back(outlier);
  }
  const OutlierFilterResult result = reject_inconsistent(samples, right_arm_limits(), {});
  size_t outliers = 0, outliers_kept = 0, inliers_kept = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const bool kept = std::any_of(result.kept.begin(), result.kept.end(),
                                  [&](const auto& s) { return s.measured == samples[i].measured; });
    outliers += wrong[i];
    outliers_kept += wrong[i] && kept;
    inliers_kept += !wrong[i] && kept;
  }
  EXPECT_LE(outliers_kept, outliers / 5) << "of " << outliers << " outliers";
  EXPECT_GE(inliers_kept, (samples.size() - outliers) * 85 / 100);
  EXPECT_EQ(result.rejected, samples.size() - result.kept.size());
}

TEST(ReachingOutlierFilter, RefusesTooFewSamplesAndBadSettings) {
  std::vector<BabbleSample> few(
      5, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(5)});
  EXPECT_THROW(reject_inconsistent(few, right_arm_limits(), {}), std::invalid_argument);
  OutlierFilterSettings bad;
  bad.max_residual_ratio = 0.5;
  std::vector<BabbleSample> enough(30, few.front());
  EXPECT_THROW(reject_inconsistent(enough, right_arm_limits(), bad), std::invalid_argument);
}

}  // namespace
