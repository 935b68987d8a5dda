// Unit activation functions and their derivatives.
#ifndef CUBSIM_NN_ACTIVATION_HPP
#define CUBSIM_NN_ACTIVATION_HPP

#include <Eigen/Dense>
#include <cstdint>
#include <string>

namespace cubsim::nn {

enum class Activation : uint32_t { Sigmoid = 0, Tanh = 1, Linear = 2 };

Eigen::VectorXd activate(Activation f, const Eigen::VectorXd& net);
// The derivative expressed through the unit's output y = f(net), which is what backprop keeps.
Eigen::VectorXd activation_slope(Activation f, const Eigen::VectorXd& output);
std::string activation_name(Activation f);
// Throws on a code that names no activation (a corrupted or newer model file).
Activation activation_from_code(uint32_t code);

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_ACTIVATION_HPP
