#include "nmft/modelling_fields.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using nmft::FuzzinessSchedule;
using nmft::ModellingFields;

TEST(Fuzziness, FollowsTheThesisSchedule) {
  const FuzzinessSchedule s;
  EXPECT_DOUBLE_EQ(s.variance(0), 1.0 + 0.03 * 0.03);
  EXPECT_NEAR(s.variance(2000), std::exp(-1.0) + 9e-4, 1e-15);
  EXPECT_NEAR(s.variance(100000), 9e-4, 1e-12);
}

TEST(ModellingFields, AssociationsAreTheNormalisedGaussianSimilarities) {
  std::mt19937_64 rng(3);
  Eigen::MatrixXd objects(3, 2);
  objects << 0.1, 0.9, 0.5, 0.4, 0.8, 0.2;
  ModellingFields nmf(objects, 2, rng);
  nmf.add_feature(0);
  nmf.run(1500);
  nmf.add_feature(1);  // a later feature has its own, larger fuzziness
  nmf.run(10);
  const Eigen::VectorXd var = nmf.active_variances();
  ASSERT_GT(var[1], var[0]);
  const Eigen::MatrixXd f = nmf.associations();
  for (int i = 0; i < 3; ++i) {
    double l[2];
    for (int k = 0; k < 2; ++k) {
      l[k] = 1;
      for (int e = 0; e < 2; ++e) {
        const double d = nmf.fields()(k, e) - objects(i, e);
        l[k] *= std::exp(-d * d / (2 * var[e])) / std::sqrt(2 * std::numbers::pi * var[e]);
      }
    }
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(f(k, i), l[k] / (l[0] + l[1]), 1e-12);
  }
}

TEST(ModellingFields, AStepFollowsTheFieldDynamics) {
  std::mt19937_64 rng(5);
  Eigen::MatrixXd objects(4, 1);
  objects << 0.1, 0.2, 0.7, 0.9;
  const double flow = 1e-6;
  ModellingFields nmf(objects, 3, rng, {}, flow);
  nmf.add_feature(0);
  nmf.run(3000);
  const Eigen::MatrixXd before = nmf.fields();
  const Eigen::MatrixXd f = nmf.associations();
  const double var = nmf.active_variances()[0];
  nmf.step();
  for (int k = 0; k < 3; ++k) {
    double rate = 0;
    for (int i = 0; i < 4; ++i) rate -= f(k, i) * (before(k, 0) - objects(i, 0)) / var;
    EXPECT_NEAR(nmf.fields()(k, 0) - before(k, 0), flow * rate, 1e-3 * std::abs(flow * rate));
  }
}

TEST(ModellingFields, OnlyAddedFeaturesMove) {
  std::mt19937_64 rng(9);
  Eigen::MatrixXd objects(2, 2);
  objects << 0.2, 0.3, 0.8, 0.6;
  ModellingFields nmf(objects, 2, rng, {}, 1e-2);
  const Eigen::MatrixXd start = nmf.fields();
  nmf.add_feature(0);
  nmf.run(200);
  EXPECT_EQ(nmf.fields().col(1), start.col(1));
  EXPECT_NE(nmf.fields().col(0), start.col(0));
  EXPECT_EQ(nmf.active_features(), std::vector<int>{0});
  EXPECT_THROW(nmf.add_feature(2), std::out_of_range);
}

TEST(ModellingFields, StaysFiniteWhenTheFuzzinessIsAtItsFloor) {
  std::mt19937_64 rng(1);
  Eigen::MatrixXd objects(3, 1);
  objects << 0.0, 0.5, 1.0;
  ModellingFields nmf(objects, 5, rng, {}, 1.0);  // steps far beyond Euler's stability limit
  nmf.add_feature(0);
  nmf.run(30000);
  EXPECT_TRUE(nmf.fields().allFinite());
  EXPECT_GE(nmf.fields().minCoeff(), 0.0);
  EXPECT_LE(nmf.fields().maxCoeff(), 1.0);
}

TEST(ModellingFields, PlottedLengthIsTheThesisVectorLength) {
  Eigen::MatrixXd values(1, 3);
  values << 0.3, 0.4, 5.0;
  EXPECT_NEAR(nmft::row_lengths(values, {0, 1})[0], std::sqrt((0.09 + 0.16) / 2), 1e-15);
}

// Re-seeding moves a surplus field (one of two coinciding ones) onto the object no field
// explains, and only when that object is far from every field in units of the fuzziness.
TEST(ModellingFields, ReseedingMovesASurplusFieldOntoTheWorstExplainedObject) {
  std::mt19937_64 rng(5);
  Eigen::MatrixXd objects(3, 1);
  objects << 0.2, 0.5, 0.8;
  ModellingFields nmf(objects, 3, rng, {}, 2e-5);
  nmf.add_feature(0);
  // Two identical fields stay identical under the dynamics: they can only hold one object.
  nmf.set_field(0, Eigen::VectorXd::Constant(1, 0.2));
  nmf.set_field(1, Eigen::VectorXd::Constant(1, 0.5));
  nmf.set_field(2, Eigen::VectorXd::Constant(1, 0.5));
  // At the start the fuzziness is ~1: every object is within reach of a field.
  EXPECT_EQ(nmf.reseed(), 0);
  nmf.run(20000);  // re-seeding is off while running; s is now ~0.03
  ASSERT_NEAR(nmf.fields()(1, 0), nmf.fields()(2, 0), 1e-12);
  EXPECT_EQ(nmf.reseed(), 1);
  nmf.run(2000);
  Eigen::VectorXd sorted = nmf.fields().col(0);
  std::sort(sorted.begin(), sorted.end());
  EXPECT_NEAR(sorted[0], 0.2, 1e-2);
  EXPECT_NEAR(sorted[1], 0.5, 1e-2);
  EXPECT_NEAR(sorted[2], 0.8, 1e-2);
  EXPECT_EQ(nmf.reseed(), 0);  // every object is explained now
  EXPECT_EQ(nmf.reseeds(), 1);
}
