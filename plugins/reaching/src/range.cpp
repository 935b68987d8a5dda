#include "reaching/range.hpp"

#include <cubsim/nn/serialize.hpp>
#include <stdexcept>
#include <string>

namespace reaching {

Eigen::VectorXd Range::normalise(const Eigen::VectorXd& value) const {
  return ((value - low).array() / (high - low).array()).matrix();
}

Eigen::VectorXd Range::denormalise(const Eigen::VectorXd& unit) const {
  return (low.array() + unit.array() * (high - low).array()).matrix();
}

void Range::check(const char* what) const {
  if (low.size() == 0 || low.size() != high.size())
    throw std::invalid_argument(std::string(what) + ": low and high differ in size");
  for (Eigen::Index i = 0; i < low.size(); ++i)
    if (!(high[i] > low[i]) || !std::isfinite(low[i]) || !std::isfinite(high[i]))
      throw std::invalid_argument(std::string(what) + ": dimension " + std::to_string(i) +
                                  " has low " + std::to_string(low[i]) + " >= high " +
                                  std::to_string(high[i]));
}

void Range::save(cubsim::StateWriter& out) const {
  cubsim::nn::put_vector(out, low);
  cubsim::nn::put_vector(out, high);
}

Range Range::load(cubsim::StateReader& in) {
  Range r;
  r.low = cubsim::nn::get_vector(in);
  r.high = cubsim::nn::get_vector(in);
  r.check("range in the model");
  return r;
}

}  // namespace reaching
