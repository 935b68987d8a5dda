// The learned inverse model of one arm: a 3-10-5 feed-forward network from the hand point
// (x, y, z in the robot's root frame) to the five arm joints, with the boxes that normalise
// its inputs (the babbled workspace) and outputs (the joints' limits, degrees).
//
// Saved with the nnkit model-file format (atomic, versioned, checksummed) as kind
// "reaching.arm_model".
#ifndef REACHING_REACHING_MODEL_HPP
#define REACHING_REACHING_MODEL_HPP

#include <cubsim/nn/mlp.hpp>
#include <string>
#include <vector>

#include "reaching/range.hpp"

namespace reaching {

class ReachingModel {
 public:
  static constexpr const char* kKind = "reaching.arm_model";
  static constexpr uint32_t kVersion = 1;

  ReachingModel(cubsim::nn::Mlp net, Range workspace, Range joints,
                std::vector<std::string> motors);

  // Joint angles (degrees, motor order) for a hand point (m, root frame). Points outside the
  // babbled workspace are clamped to its box: the network has never seen beyond it.
  Eigen::VectorXd joints_for(const Eigen::Vector3d& hand_point) const;
  // The same in normalised units (network output, 0..1).
  Eigen::VectorXd normalised_joints_for(const Eigen::Vector3d& hand_point) const;

  const cubsim::nn::Mlp& net() const { return net_; }
  cubsim::nn::Mlp& net() { return net_; }
  const Range& workspace() const { return workspace_; }
  const Range& joints() const { return joints_; }
  const std::vector<std::string>& motors() const { return motors_; }

  void save(cubsim::StateWriter& out) const;
  static ReachingModel load(cubsim::StateReader& in);

 private:
  cubsim::nn::Mlp net_;
  Range workspace_, joints_;
  std::vector<std::string> motors_;
};

}  // namespace reaching

#endif  // REACHING_REACHING_MODEL_HPP
