// One motor-babbling sample: where the hand point was (as the learner measured it, and as the
// simulator knows it) and the five joint angles that put it there.
#ifndef REACHING_BABBLE_SAMPLE_HPP
#define REACHING_BABBLE_SAMPLE_HPP

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace reaching {

struct BabbleSample {
  Eigen::Vector3d measured;      // m, root frame: vision's estimate, or the truth
  Eigen::Vector3d ground_truth;  // m, root frame, from the simulator
  Eigen::VectorXd joints;        // degrees, motor order
};

// CSV with the header `x,y,z,true_x,true_y,true_z,<joint labels>`.
void write_samples_csv(const std::string& path, const std::vector<BabbleSample>& samples);
// Throws std::runtime_error naming the file and line for anything malformed.
std::vector<BabbleSample> read_samples_csv(const std::string& path);

}  // namespace reaching

#endif  // REACHING_BABBLE_SAMPLE_HPP
