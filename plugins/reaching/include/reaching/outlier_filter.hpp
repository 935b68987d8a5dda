// Babbling samples whose seen hand point disagrees with the arm's other postures. The hand point
// is a smooth function of the five joints, so a forward model fitted to every sample (joints ->
// seen hand point, a small MLP) predicts where each sample's hand should have been seen; a
// sample far from its prediction was seen at the wrong place (a template that matched the
// fingers or the wrist instead of the hand point). No ground truth is used.
#ifndef REACHING_OUTLIER_FILTER_HPP
#define REACHING_OUTLIER_FILTER_HPP

#include <cstdint>
#include <vector>

#include "reaching/babble_sample.hpp"
#include "reaching/range.hpp"

namespace reaching {

struct OutlierFilterSettings {
  double max_residual_ratio = 2.5;  // rejected beyond this many times the median residual
  int rounds = 3;                 // refits, each on the samples the previous one kept
  long epochs = 1000;              // passes over the samples per fit
  int hidden = 30;
  double learning_rate = 0.1;
  uint64_t seed = 1;
};

struct OutlierFilterResult {
  std::vector<BabbleSample> kept;  // in their babbling order
  size_t rejected = 0;
  double median_residual_m = 0;  // of the last fit, over the samples kept
};

// Throws std::invalid_argument for fewer than 20 samples or settings out of range.
OutlierFilterResult reject_inconsistent(const std::vector<BabbleSample>& samples,
                                        const Range& joint_limits,
                                        const OutlierFilterSettings& settings);

}  // namespace reaching

#endif  // REACHING_OUTLIER_FILTER_HPP
