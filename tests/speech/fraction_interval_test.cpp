// The exact interval of a measured fraction (fraction_interval.hpp), against the beta
// distribution's quantiles (the Clopper-Pearson bounds, computed independently), its edges, and
// broken input refused.
#include "speech/fraction_interval.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using cubsim::speech::exact_interval;

TEST(FractionInterval, IsTheClopperPearsonIntervalOfTheHeldOutFigures) {
  // The words' file held out: 608 of 640 known words heard right, 287 of 320 unknown rejected.
  // Bounds from the beta distribution's 2.5 % and 97.5 % quantiles.
  const auto heard = exact_interval(608, 640);
  EXPECT_NEAR(heard.low, 0.930145185, 1e-8);
  EXPECT_NEAR(heard.high, 0.965552141, 1e-8);
  const auto rejected = exact_interval(287, 320);
  EXPECT_NEAR(rejected.low, 0.858228233, 1e-8);
  EXPECT_NEAR(rejected.high, 0.927944017, 1e-8);
  const auto one_of_two = exact_interval(1, 2);
  EXPECT_NEAR(one_of_two.low, 0.012579117, 1e-8);
  EXPECT_NEAR(one_of_two.high, 0.987420883, 1e-8);
}

TEST(FractionInterval, ReachesTheEdgesOnlyForNoneOrAll) {
  const auto none = exact_interval(0, 20);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.168433471, 1e-8);
  const auto all = exact_interval(20, 20);
  EXPECT_NEAR(all.low, 0.831566529, 1e-8);
  EXPECT_EQ(all.high, 1.0);
  const auto no_trials = exact_interval(0, 0);
  EXPECT_EQ(no_trials.low, 0.0);
  EXPECT_EQ(no_trials.high, 1.0);
  // A wider confidence gives a wider interval around the same share.
  const auto wide = exact_interval(608, 640, 0.99);
  EXPECT_LT(wide.low, exact_interval(608, 640).low);
  EXPECT_GT(wide.high, exact_interval(608, 640).high);
}

TEST(FractionInterval, RefusesSuccessesOutsideTheTrialsAndConfidencesOutsideZeroToOne) {
  EXPECT_THROW(exact_interval(5, 4), std::invalid_argument);
  EXPECT_THROW(exact_interval(-1, 4), std::invalid_argument);
  EXPECT_THROW(exact_interval(1, -4), std::invalid_argument);
  for (const double confidence : {0.0, 1.0, -0.5, 2.0})
    EXPECT_THROW(exact_interval(1, 4, confidence), std::invalid_argument);
}

}  // namespace
