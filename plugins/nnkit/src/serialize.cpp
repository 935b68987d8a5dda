#include "cubsim/nn/serialize.hpp"

#include <stdexcept>
#include <vector>

namespace cubsim::nn {

void put_matrix(StateWriter& out, const Eigen::MatrixXd& m) {
  out.put(static_cast<int64_t>(m.rows()));
  out.put(static_cast<int64_t>(m.cols()));
  out.put(std::vector<double>(m.data(), m.data() + m.size()));
}

Eigen::MatrixXd get_matrix(StateReader& in) {
  const auto rows = in.get<int64_t>();
  const auto cols = in.get<int64_t>();
  const std::vector<double> data = in.get_vector<double>();
  if (rows < 0 || cols < 0 ||
      static_cast<uint64_t>(rows) * static_cast<uint64_t>(cols) != data.size())
    throw std::runtime_error("matrix of " + std::to_string(rows) + "x" + std::to_string(cols) +
                             " holds " + std::to_string(data.size()) + " values");
  return Eigen::Map<const Eigen::MatrixXd>(data.data(), rows, cols);
}

void put_vector(StateWriter& out, const Eigen::VectorXd& v) {
  put_matrix(out, v);
}

Eigen::VectorXd get_vector(StateReader& in) {
  const Eigen::MatrixXd m = get_matrix(in);
  if (m.cols() != 1 && m.size() != 0) throw std::runtime_error("expected a column vector");
  return m.reshaped();
}

}  // namespace cubsim::nn
