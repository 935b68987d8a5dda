// A box of values mapped to [0, 1] per dimension: the network sees hand positions and joint
// angles only in this normalised form (thesis section 6.3.1: "normalised from 0 to 1").
#ifndef REACHING_RANGE_HPP
#define REACHING_RANGE_HPP

#include <Eigen/Dense>
#include <cubsim/state.hpp>

namespace reaching {

struct Range {
  Eigen::VectorXd low, high;

  Eigen::VectorXd normalise(const Eigen::VectorXd& value) const;
  Eigen::VectorXd denormalise(const Eigen::VectorXd& unit) const;
  // Throws std::invalid_argument unless every high exceeds its low.
  void check(const char* what) const;

  void save(cubsim::StateWriter& out) const;
  static Range load(cubsim::StateReader& in);
};

}  // namespace reaching

#endif  // REACHING_RANGE_HPP
