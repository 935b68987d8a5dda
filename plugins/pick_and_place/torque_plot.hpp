// Panels of torque against time, drawn with OpenCV, laid out like the thesis's Figures 25-26.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pick_and_place {

struct Panel {
  std::string title;
  std::vector<double> values;  // N m, one per time sample
};

// Writes a PNG of the panels in a grid of `columns`, sharing the time axis `time` (s).
void write_torque_plot(const std::filesystem::path& file, const std::vector<double>& time,
                       const std::vector<Panel>& panels, int columns);

}  // namespace pick_and_place
