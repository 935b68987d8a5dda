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

namespace {
ModellingFields settled_fields(const std::vector<double>& objects,
                               const std::vector<double>& fields) {
  std::mt19937_64 rng(5);
  Eigen::MatrixXd o = Eigen::Map<const Eigen::VectorXd>(objects.data(), objects.size());
  ModellingFields nmf(o, static_cast<int>(fields.size()), rng, {}, 2e-5);
  nmf.add_feature(0);
  for (size_t k = 0; k < fields.size(); ++k)
    nmf.set_field(static_cast<int>(k), Eigen::VectorXd::Constant(1, fields[k]));
  nmf.run(20000);  // re-seeding is off while running; s is now ~0.03
  return nmf;
}

std::vector<double> sorted_fields(const ModellingFields& nmf) {
  std::vector<double> v(nmf.fields().col(0).begin(), nmf.fields().col(0).end());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

// Two identical fields stay identical under the dynamics; when the model they form holds two
// distinct objects, re-seeding puts the lighter one onto the object the model explains worst.
TEST(ModellingFields, ReseedingSeparatesCoincidingFieldsOntoTheDistinctObjectsTheyHold) {
  ModellingFields nmf = settled_fields({0.2, 0.5, 0.8}, {0.2, 0.5, 0.5});
  ASSERT_NEAR(nmf.fields()(1, 0), nmf.fields()(2, 0), 1e-12);
  EXPECT_EQ(nmf.reseed(), 1);
  nmf.run(2000);
  const std::vector<double> fields = sorted_fields(nmf);
  EXPECT_NEAR(fields[0], 0.2, 1e-2);
  EXPECT_NEAR(fields[1], 0.5, 1e-2);
  EXPECT_NEAR(fields[2], 0.8, 1e-2);
  EXPECT_EQ(nmf.reseed(), 0);  // every object is explained now
  EXPECT_EQ(nmf.reseeds(), 1);
}

// Thesis Figure 12: two fields on the two identical 0.5 objects are one model, and stay so.
TEST(ModellingFields, ReseedingLeavesTwoFieldsOnTwoIdenticalObjects) {
  ModellingFields nmf = settled_fields({0.2, 0.5, 0.5}, {0.2, 0.5, 0.5});
  EXPECT_EQ(nmf.reseed(), 0);
}

// Three fields on two objects have one too many; a field between 0.1 and 0.2 holds two objects
// and has one too few. Re-seeding moves the surplus field over, before the fuzziness alone
// would show that 0.1 or 0.2 is out of reach.
TEST(ModellingFields, ReseedingMovesAFieldFromAModelWithTooManyToOneWithTooFew) {
  ModellingFields nmf = settled_fields({0.1, 0.2, 0.5, 0.5}, {0.15, 0.5, 0.5, 0.5});
  EXPECT_EQ(nmf.reseed(), 1);
  nmf.run(2000);
  const std::vector<double> fields = sorted_fields(nmf);
  EXPECT_NEAR(fields[0], 0.1, 1e-2);
  EXPECT_NEAR(fields[1], 0.2, 1e-2);
  EXPECT_NEAR(fields[2], 0.5, 1e-2);
  EXPECT_NEAR(fields[3], 0.5, 1e-2);
  EXPECT_EQ(nmf.reseed(), 0);
}

// While the fuzziness is large no object is out of a field's reach and no model holds one of
// its own (more than half its association): nothing moves, whether the five fields are spread
// or all within the model tolerance of one another.
TEST(ModellingFields, ReseedingWaitsWhileTheFuzzinessIsLarge) {
  std::mt19937_64 rng(5);
  Eigen::MatrixXd objects(5, 1);
  objects << 0.1, 0.2, 0.3, 0.5, 0.5;
  for (double spacing : {0.1, 0.001}) {
    ModellingFields nmf(objects, 5, rng, {}, 2e-5);
    nmf.add_feature(0);
    for (int k = 0; k < 5; ++k) nmf.set_field(k, Eigen::VectorXd::Constant(1, 0.15 + spacing * k));
    EXPECT_EQ(nmf.reseed(), 0) << "fields " << spacing << " apart";
  }
}
