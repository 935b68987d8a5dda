#include "text_command.hpp"

#include <cubsim/nn/model_file.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "enactive/commands.hpp"
#include "speech/speech_model.hpp"

namespace enactive_eval {

CommandPbs load_command_pbs(const std::filesystem::path& speech_model) {
  const auto model = cubsim::nn::load_model<cubsim::speech::SpeechModel>(speech_model);
  CommandPbs pbs;
  for (size_t i = 0; i < model.labels().size() && i < model.word_pbs().size(); ++i) {
    const auto& pb = model.word_pbs()[i];
    if (pb.size() != 2)
      throw std::runtime_error(speech_model.string() + ": PB vectors have " +
                               std::to_string(pb.size()) + " values; goal selection takes 2");
    pbs[model.labels()[i]] = {pb(0), pb(1)};
  }
  for (const auto& c : cubsim::enactive::all_commands())
    if (!pbs.count(c.text))
      throw std::runtime_error(speech_model.string() + " has no word '" + c.text +
                               "' (give the enactive worlds' speech model, parameter "
                               "speech_model)");
  return pbs;
}

std::string heard_word_message(const std::string& word) {
  return nlohmann::json{{"word", word}, {"confidence", 1.0}}.dump();
}

}  // namespace enactive_eval
