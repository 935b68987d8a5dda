// The experiments' vocabularies (thesis Tables 17, 18 and 21) and, for each, words outside it
// that a recogniser must reject.
#ifndef CUBSIM_SPEECH_VOCABULARY_HPP
#define CUBSIM_SPEECH_VOCABULARY_HPP

#include <string>
#include <vector>

namespace cubsim::speech {

struct Vocabulary {
  std::string name;  // "words", "phrases" or "commands"
  std::vector<std::string> labels;
  std::vector<std::string> out_of_vocabulary;
  // Beyond the thesis: other words and phrases, said only by training voices, that an utterance
  // is also compared with (a filler, or garbage, model): one nearer a filler than to any word of
  // the vocabulary is rejected. They share no word with the out-of-vocabulary lists, which the
  // evaluation tests rejection with, other than words of the vocabulary itself; none for the
  // commands.
  std::vector<std::string> fillers;
};

// Throws std::invalid_argument listing the names when `name` is none of them.
Vocabulary vocabulary(const std::string& name);
std::vector<std::string> vocabulary_names();

// "small blue ball" <-> "small_blue_ball", the form used in corpus file names.
std::string label_to_file_stem(const std::string& label);
std::string file_stem_to_label(const std::string& stem);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_VOCABULARY_HPP
