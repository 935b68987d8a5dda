// The field-evolution plot of the thesis's Figures 12–16, 20 and 21: each field's length
// S_k against t/50, with the objects' lengths marked at the right and the steps at which
// features joined drawn as dashed lines.
#ifndef NMFT_FIELD_PLOT_HPP
#define NMFT_FIELD_PLOT_HPP

#include <filesystem>

#include "nmft/simulations.hpp"

namespace nmft {

// Writes a PNG; throws std::runtime_error naming the file if it cannot be written.
void write_field_plot(const std::filesystem::path& file, const SimulationSpec& spec,
                      const SimulationResult& result);

}  // namespace nmft

#endif  // NMFT_FIELD_PLOT_HPP
