#include "cubsim/nn/random.hpp"

#include <cmath>
#include <numbers>

namespace cubsim::nn {

double uniform01(Rng& rng) {
  // The top 53 bits fill a double's mantissa exactly.
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniform(Rng& rng, double low, double high) {
  return low + (high - low) * uniform01(rng);
}

double normal(Rng& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: log stays finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Eigen::MatrixXd uniform_matrix(Rng& rng, Eigen::Index rows, Eigen::Index cols, double low,
                               double high) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c)
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = uniform(rng, low, high);
  return m;
}

}  // namespace cubsim::nn
