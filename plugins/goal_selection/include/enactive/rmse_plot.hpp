// A training curve as a PNG (OpenCV drawing): iterations along x, RMSE up y.
#ifndef CUBSIM_ENACTIVE_RMSE_PLOT_HPP
#define CUBSIM_ENACTIVE_RMSE_PLOT_HPP

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace cubsim::enactive {

void write_rmse_plot(const std::filesystem::path& png,
                     const std::vector<std::pair<int, double>>& curve, const std::string& title);

}  // namespace cubsim::enactive

#endif  // CUBSIM_ENACTIVE_RMSE_PLOT_HPP
