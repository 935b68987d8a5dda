#include "reaching/reaching_model.hpp"

#include <stdexcept>

namespace reaching {

ReachingModel::ReachingModel(cubsim::nn::Mlp net, Range workspace, Range joints,
                             std::vector<std::string> motors)
    : net_(std::move(net)),
      workspace_(std::move(workspace)),
      joints_(std::move(joints)),
      motors_(std::move(motors)) {
  workspace_.check("workspace");
  joints_.check("joint limits");
  if (net_.input_size() != 3 || workspace_.low.size() != 3)
    throw std::invalid_argument("a reaching model maps 3 coordinates, this one takes " +
                                std::to_string(net_.input_size()));
  if (net_.output_size() != joints_.low.size() ||
      static_cast<size_t>(net_.output_size()) != motors_.size())
    throw std::invalid_argument(
        "a reaching model needs one output, limit and motor name per joint");
}

Eigen::VectorXd ReachingModel::normalised_joints_for(const Eigen::Vector3d& hand_point) const {
  const Eigen::VectorXd unit = workspace_.normalise(hand_point).cwiseMax(0.0).cwiseMin(1.0);
  return net_.forward(unit);
}

Eigen::VectorXd ReachingModel::joints_for(const Eigen::Vector3d& hand_point) const {
  return joints_.denormalise(normalised_joints_for(hand_point));
}

void ReachingModel::save(cubsim::StateWriter& out) const {
  net_.save(out);
  workspace_.save(out);
  joints_.save(out);
  out.put(motors_);
}

ReachingModel ReachingModel::load(cubsim::StateReader& in) {
  cubsim::nn::Mlp net = cubsim::nn::Mlp::load(in);
  Range workspace = Range::load(in);
  Range joints = Range::load(in);
  auto motors = in.get_vector<std::string>();
  return ReachingModel(std::move(net), std::move(workspace), std::move(joints), std::move(motors));
}

}  // namespace reaching
