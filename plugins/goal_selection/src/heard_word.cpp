#include "enactive/heard_word.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace cubsim::enactive {

HeardWord parse_heard_word(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    return {j.at("word").get<std::string>(), j.value("confidence", 0.0)};
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument("/speech/word message '" + text +
                                "' is not {\"word\": \"...\", \"confidence\": c}");
  }
}

}  // namespace cubsim::enactive
