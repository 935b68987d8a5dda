#include "nmft/lexicon.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>

namespace nmft {

namespace {
constexpr std::string_view kConsonants = "BCDFGHJKLMNPQRSTVWXZ";
constexpr std::string_view kVowels = "AEIOU";
constexpr double kWordCount = 20.0 * 5.0 * 20.0;

size_t index_in(std::string_view letters, char c, const std::string& word) {
  const size_t i = letters.find(c);
  if (i == std::string_view::npos)
    throw std::invalid_argument("'" + word + "' is not a consonant-vowel-consonant word");
  return i;
}
}  // namespace

Lexicon::Lexicon(int count, std::mt19937_64& rng) {
  if (count < 0 || count > static_cast<int>(kWordCount))
    throw std::invalid_argument("a CVC lexicon holds at most 2000 words");
  std::set<std::string> taken;
  while (static_cast<int>(words_.size()) < count) {
    const std::string w{kConsonants[rng() % kConsonants.size()], kVowels[rng() % kVowels.size()],
                        kConsonants[rng() % kConsonants.size()]};
    if (taken.insert(w).second) words_.push_back(w);
  }
}

Lexicon::Lexicon(std::vector<std::string> words) : words_(std::move(words)) {
  for (const auto& w : words_) feature_of(w);
}

double Lexicon::feature_of(const std::string& word) {
  if (word.size() != 3) throw std::invalid_argument("'" + word + "' is not a three-letter word");
  const size_t rank =
      (index_in(kConsonants, word[0], word) * kVowels.size() + index_in(kVowels, word[1], word)) *
          kConsonants.size() +
      index_in(kConsonants, word[2], word);
  return static_cast<double>(rank) / (kWordCount - 1);
}

double Lexicon::feature(int word) const {
  return feature_of(words_.at(word));
}

int Lexicon::nearest(double value) const {
  int best = -1;
  double best_distance = INFINITY;
  for (int w = 0; w < static_cast<int>(words_.size()); ++w) {
    const double d = std::abs(feature(w) - value);
    if (d < best_distance) best = w, best_distance = d;
  }
  return best;
}

}  // namespace nmft
