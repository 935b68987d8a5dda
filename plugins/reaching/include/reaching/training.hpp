// Training the reaching network as in thesis Table 15: the first train_size samples teach,
// the rest test; on-line back-propagation, one iteration = one pass over the training samples
// in a fresh random order.
#ifndef REACHING_TRAINING_HPP
#define REACHING_TRAINING_HPP

#include <cstdint>
#include <functional>
#include <vector>

#include "reaching/babble_sample.hpp"
#include "reaching/reaching_model.hpp"

namespace reaching {

struct TrainingSettings {
  int train_size = 2500;
  long iterations = 50000;
  double learning_rate = 0.05;
  double momentum = 0.0;
  int hidden = 10;
  int curve_points = 100;  // how many times the RMSE curve (Figure 41) is sampled
  uint64_t seed = 1;
};

struct RmsePoint {
  long iteration;
  double train_rmse, test_rmse;
};

struct TrainingResult {
  ReachingModel model;
  std::vector<RmsePoint> curve;
  double train_rmse = 0, test_rmse = 0;
  std::vector<double> joint_test_rmse;  // per joint, normalised units
  double seconds = 0;                   // wall-clock training time
};

// Inputs are the samples' measured hand points; targets their joints normalised to joint_limits
// (degrees). progress(iteration) is called now and then. Throws std::invalid_argument when
// there are too few samples or the settings are out of range.
TrainingResult train_reaching(const std::vector<BabbleSample>& samples, const Range& joint_limits,
                              const std::vector<std::string>& motors,
                              const TrainingSettings& settings,
                              const std::function<void(long)>& progress = {});

// Root mean square error over every joint of every sample, in normalised joint units.
double normalised_rmse(const ReachingModel& model, const std::vector<BabbleSample>& samples);
std::vector<double> joint_rmse(const ReachingModel& model,
                               const std::vector<BabbleSample>& samples);

// The babbled workspace: the box around the measured hand points, widened by `margin` of its
// size on every side.
Range workspace_of(const std::vector<BabbleSample>& samples, double margin = 0.05);

}  // namespace reaching

#endif  // REACHING_TRAINING_HPP
