// Eigen values in the SDK's state blobs (cubsim/state.hpp): the one binary layout shared by
// model files and by plugins' save_state / load_state.
#ifndef CUBSIM_NN_SERIALIZE_HPP
#define CUBSIM_NN_SERIALIZE_HPP

#include <Eigen/Dense>
#include <cubsim/state.hpp>

namespace cubsim::nn {

void put_matrix(StateWriter& out, const Eigen::MatrixXd& m);
Eigen::MatrixXd get_matrix(StateReader& in);
void put_vector(StateWriter& out, const Eigen::VectorXd& v);
Eigen::VectorXd get_vector(StateReader& in);

}  // namespace cubsim::nn

#endif  // CUBSIM_NN_SERIALIZE_HPP
