// Associative reward–penalty learning (A_R-P; Barto & Jordan 1987) for stochastic output units.
//
// Binary units fire (y = 1) with probability p = sigmoid(net). After a reward r in [0, 1]
// (1 = success, 0 = failure) each unit's net input is pushed by
//   e = r (y - p) + lambda (1 - r) (1 - y - p),
// towards repeating a rewarded action and, lambda times as strongly, towards the opposite
// of a penalised one. Continuous units draw y = mean + sd * N(0, 1) and use
//   e = (r - lambda (1 - r)) (y - mean) / sd.
// Hidden layers learn by back-propagating e, as in Barto & Jordan's layered networks: the
// functions below return the delta to hand to Mlp::backward, whose descent step then
// follows e uphill:
//   MlpTrace t = net.trace(x);
//   Eigen::VectorXd y = sample_binary(t.output(), rng);
//   ... act, observe reward r ...
//   net.apply(net.backward(t, arp_binary_delta(t.output(), y, r, lambda)).weights, rate, m);
#ifndef CUBSIM_NN_ARP_HPP
#define CUBSIM_NN_ARP_HPP

#include <Eigen/Dense>

#include "cubsim/nn/random.hpp"

namespace cubsim::nn {

// 0/1 actions, unit u firing with probability probability[u].
Eigen::VectorXd sample_binary(const Eigen::VectorXd& probability, Rng& rng);
// Gaussian exploration around the mean outputs.
Eigen::VectorXd sample_gaussian(const Eigen::VectorXd& mean, double sd, Rng& rng);

// Deltas at the output units' net input (sigmoid output units), to be descended.
Eigen::VectorXd arp_binary_delta(const Eigen::VectorXd& probability, const Eigen::VectorXd& action,
                                 double reward, double penalty_factor);
Eigen::VectorXd arp_continuous_delta(const Eigen::VectorXd& mean, const Eigen::VectorXd& action,
                                     double sd, double reward, double penalty_factor);

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_ARP_HPP
