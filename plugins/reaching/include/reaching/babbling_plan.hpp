// Where motor babbling may go: a box of the five joints (degrees) inside their limits, and the
// random postures drawn from it.
#ifndef REACHING_BABBLING_PLAN_HPP
#define REACHING_BABBLING_PLAN_HPP

#include <Eigen/Dense>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "reaching/range.hpp"

namespace reaching {

// The default box for either arm (the motors' signs are anatomical, so one box serves both):
// the hand point in front of the chest from below table height to about 25 cm above it, the
// palm facing down in 98 % of the postures (see README.md).
Range default_babbling_box();

// Throws std::invalid_argument naming the joint when the box leaves the joint limits.
void check_babbling_box(const Range& box, const Range& limits,
                        const std::array<std::string, 5>& motors);

// One posture drawn uniformly from the box; uniform01 gives numbers in [0, 1).
Eigen::VectorXd random_posture(const Range& box, const std::function<double()>& uniform01);

// `count` postures drawn uniformly from the box, put in a short-path order (greedy nearest
// neighbour in normalised joint space): the set stays uniformly random, but consecutive moves
// are short, so babbling takes a fraction of the simulated time.
std::vector<Eigen::VectorXd> babbling_postures(const Range& box, int count,
                                               const std::function<double()>& uniform01);

}  // namespace reaching

#endif  // REACHING_BABBLING_PLAN_HPP
