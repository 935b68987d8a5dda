// Commands given as text (the evaluation's `hear=text`): the motor side measured without speech.
// The experimenter publishes what the speech plugin would on hearing the command right: the
// command's learned PB (from the speech model the robot uses) and the word.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>

namespace enactive_eval {

using CommandPbs = std::map<std::string, std::array<double, 2>>;

// Each word's learned PB in a speech model file. Throws std::runtime_error naming the file when
// it cannot be read, has PBs of another size, or lacks one of the 28 commands.
CommandPbs load_command_pbs(const std::filesystem::path& speech_model);

// The /speech/word message for a word heard with full confidence.
std::string heard_word_message(const std::string& word);

}  // namespace enactive_eval
