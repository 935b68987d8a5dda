// A /speech/word message: {"word": "...", "confidence": c}; the word is empty when the speech
// plugin rejected the utterance as unknown or noise.
#ifndef CUBSIM_ENACTIVE_HEARD_WORD_HPP
#define CUBSIM_ENACTIVE_HEARD_WORD_HPP

#include <string>

namespace cubsim::enactive {

struct HeardWord {
  std::string word;
  double confidence = 0;
};

// Throws std::invalid_argument quoting the text when it is not such a JSON object.
HeardWord parse_heard_word(const std::string& json);

}  // namespace cubsim::enactive

#endif  // CUBSIM_ENACTIVE_HEARD_WORD_HPP
