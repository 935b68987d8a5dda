// Seeded random numbers for the kit. Every function takes the caller's generator, so a model
// is reproducible from its seed alone; the conversions use only the generator's raw bits, so
// the same seed gives the same numbers with any standard library.
#ifndef CUBSIM_NN_RANDOM_HPP
#define CUBSIM_NN_RANDOM_HPP

#include <Eigen/Dense>
#include <random>

namespace cubsim::nn {

using Rng = std::mt19937_64;

// Uniform in [0, 1).
double uniform01(Rng& rng);
double uniform(Rng& rng, double low, double high);
// Standard normal (Box–Muller).
double normal(Rng& rng);
// A matrix of independent uniform values in [low, high).
Eigen::MatrixXd uniform_matrix(Rng& rng, Eigen::Index rows, Eigen::Index cols, double low,
                               double high);

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_RANDOM_HPP
