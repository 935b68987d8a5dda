// Central finite differences of a loss over every entry of a set of matrices.
#ifndef CUBSIM_TESTS_NNKIT_GRADIENT_CHECK_HPP
#define CUBSIM_TESTS_NNKIT_GRADIENT_CHECK_HPP

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

// The largest relative difference between `analytic` and the numerical gradient of `loss`
// with respect to the entries of `parameters` (perturbed in place and restored).
inline double worst_relative_gradient_error(std::vector<Eigen::MatrixXd>& parameters,
                                            const std::vector<Eigen::MatrixXd>& analytic,
                                            const std::function<double()>& loss) {
  constexpr double h = 1e-6;
  double worst = 0;
  for (size_t l = 0; l < parameters.size(); ++l) {
    for (Eigen::Index i = 0; i < parameters[l].size(); ++i) {
      double& w = parameters[l].data()[i];
      const double saved = w;
      w = saved + h;
      const double up = loss();
      w = saved - h;
      const double down = loss();
      w = saved;
      const double numeric = (up - down) / (2 * h);
      const double exact = analytic[l].data()[i];
      const double scale = std::max({1e-6, std::abs(numeric), std::abs(exact)});
      worst = std::max(worst, std::abs(numeric - exact) / scale);
    }
  }
  return worst;
}

#endif  // CUBSIM_TESTS_NNKIT_GRADIENT_CHECK_HPP
