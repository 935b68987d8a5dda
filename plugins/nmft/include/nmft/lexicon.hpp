// The learner's lexicon: one consonant–vowel–consonant word per action (thesis Table 5:
// XUS, GAP, HES, ...), and the single "phonetic feature" value that stands for a word.
//
// A word's feature is its rank among all CVC words in alphabetical order, scaled to [0, 1],
// so that different words always give different values.
#ifndef NMFT_LEXICON_HPP
#define NMFT_LEXICON_HPP

#include <random>
#include <string>
#include <vector>

namespace nmft {

class Lexicon {
 public:
  // `count` distinct random CVC words.
  Lexicon(int count, std::mt19937_64& rng);
  explicit Lexicon(std::vector<std::string> words);

  const std::vector<std::string>& words() const { return words_; }
  double feature(int word) const;
  // The index of the lexicon's word whose feature is nearest to `value`.
  int nearest(double value) const;

  static double feature_of(const std::string& word);  // throws unless the word is CVC

 private:
  std::vector<std::string> words_;
};

}  // namespace nmft

#endif  // NMFT_LEXICON_HPP
