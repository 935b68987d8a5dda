#include "speech/fraction_interval.hpp"

#include <boost/math/distributions/binomial.hpp>
#include <stdexcept>
#include <string>

namespace cubsim::speech {

FractionInterval exact_interval(long successes, long trials, double confidence) {
  if (trials < 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("a fraction of " + std::to_string(successes) + " in " +
                                std::to_string(trials) +
                                " trials: successes must lie in 0..trials");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("an interval's confidence lies between 0 and 1, not " +
                                std::to_string(confidence));
  if (trials == 0) return {};
  using boost::math::binomial_distribution;
  const double tail = (1 - confidence) / 2;
  const auto n = static_cast<double>(trials), k = static_cast<double>(successes);
  return {binomial_distribution<>::find_lower_bound_on_p(
              n, k, tail, binomial_distribution<>::clopper_pearson_exact_interval),
          binomial_distribution<>::find_upper_bound_on_p(
              n, k, tail, binomial_distribution<>::clopper_pearson_exact_interval)};
}

}  // namespace cubsim::speech
