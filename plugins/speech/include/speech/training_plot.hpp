// The training figure: left, each word's PB vector from (0.5, 0.5) to where it settled (as
// thesis Figures 55, 60 and 65, seen from above the time axis); right, the RNNPB's mean
// squared prediction error over the epochs on a log scale (Figures 56, 61 and 66).
#ifndef CUBSIM_SPEECH_TRAINING_PLOT_HPP
#define CUBSIM_SPEECH_TRAINING_PLOT_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "speech/speech_trainer.hpp"

namespace cubsim::speech {

// Throws naming the file when it cannot be written.
void write_training_plot(const std::filesystem::path& path, const TrainingRecord& record,
                         const std::vector<std::string>& labels, const std::string& title);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_TRAINING_PLOT_HPP
