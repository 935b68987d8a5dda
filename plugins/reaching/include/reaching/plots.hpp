// The thesis's reaching figures as PNG files (OpenCV drawing).
#ifndef REACHING_PLOTS_HPP
#define REACHING_PLOTS_HPP

#include <string>
#include <vector>

#include "reaching/babble_sample.hpp"
#include "reaching/reaching_model.hpp"
#include "reaching/training.hpp"

namespace reaching {

// A series of y values at x = 0, 1, 2, ... (or at the given xs) drawn in one colour.
struct Series {
  std::string label;
  std::vector<double> xs, ys;
  double r = 0, g = 0, b = 0;
};

// Figure 41: training and test RMSE against iterations.
void plot_rmse_curve(const std::string& path, const std::vector<RmsePoint>& curve);
// Figure 42: for the first `count` test samples, each joint's target and the network's output,
// normalised, one panel per joint.
void plot_joint_fit(const std::string& path, const ReachingModel& model,
                    const std::vector<BabbleSample>& test, int count = 150);
// Figure 44: object and hand positions (x, y, z panels) for every trial.
void plot_reach_results(const std::string& path, const std::vector<Eigen::Vector3d>& targets,
                        const std::vector<Eigen::Vector3d>& hands);
// Panels stacked vertically, each with its own title and series; written to path.
void plot_panels(const std::string& path, const std::vector<std::string>& titles,
                 const std::vector<std::vector<Series>>& panels, const std::string& x_label);

}  // namespace reaching

#endif  // REACHING_PLOTS_HPP
