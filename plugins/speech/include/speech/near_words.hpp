// Beyond the thesis (the sixteenth round): near words, fillers made from the vocabulary itself.
// A near word is a word of the vocabulary with one sound changed, dropped or added ("green"
// -> "treen", "gren", "grin", "sgreen"), said by espeak-ng from its phonemes. The words a
// recogniser must reject are often one or two sounds from a known word (tree, from green); a
// filler one sound from every known word lies between the word and such a neighbour, so the
// neighbour is heard nearer the filler than the word. They are labelled `near-<word>-<k>` and
// are fillers like the vocabulary's (never said by a held-out voice).
#ifndef CUBSIM_SPEECH_NEAR_WORDS_HPP
#define CUBSIM_SPEECH_NEAR_WORDS_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "speech/phoneme_alignment.hpp"

namespace cubsim::speech {

struct NearWord {
  std::string label;     // near-<word>-<k>
  std::string phonemes;  // espeak-ng phoneme input, e.g. "tr'i:n" (said as [[tr'i:n]])
  bool operator==(const NearWord&) const = default;
};

bool is_near_word(const std::string& label);

// Whether an espeak-ng phoneme mnemonic is a vowel ("i:", "@L", "aI", "0", "3:").
bool is_vowel(const std::string& phoneme);

// The sounds of a word as espeak-ng said it: its phonemes without the pauses.
std::vector<std::string> sounds_of(const PhonemeAlignment& said);

// `count` near words of `word` from how espeak-ng said it (`said`): one sound substituted by
// another of its kind (consonant or vowel), a consonant dropped, or one added before or after,
// chosen in an order fixed by the word's name; none sounding as any of `vocabulary_sounds`
// (the vocabulary's words as said) or as another. The stress goes on the longest vowel. Throws
// naming the word when it has no vowel or too few near words can be made.
std::vector<NearWord> near_words(const std::string& word, const PhonemeAlignment& said,
                                 const std::vector<std::vector<std::string>>& vocabulary_sounds,
                                 int count);

// The index of a corpus's near words (near_words.txt): one "LABEL PHONEMES" per line, so that
// a corpus extended later says the same near words. Written atomically; read with errors
// naming the file and the line.
void write_near_words(const std::filesystem::path& path, const std::vector<NearWord>& words);
std::vector<NearWord> read_near_words(const std::filesystem::path& path);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_NEAR_WORDS_HPP
