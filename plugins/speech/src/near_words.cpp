#include "speech/near_words.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "speech/text_file.hpp"

namespace cubsim::speech {
namespace {

constexpr char kPrefix[] = "near-";

// The English sounds a near word may take, by espeak-ng's mnemonics.
const std::vector<std::string>& consonants() {
  static const std::vector<std::string> c = {"p", "b", "t", "d", "k", "g", "f", "v", "s", "z",
                                             "S", "m", "n", "l", "r", "w", "j", "h", "T"};
  return c;
}
const std::vector<std::string>& vowels() {
  static const std::vector<std::string> v = {"a",  "A:", "E",  "I",  "i:", "0",  "O:", "U",
                                             "u:", "V",  "3:", "eI", "aI", "OI", "oU", "aU"};
  return v;
}

struct Candidate {
  std::vector<std::string> sounds;
  size_t stressed = 0;  // the index of the stressed vowel
};

// Whether a sound added before or after a word keeps it an English-like word: any consonant
// before a vowel or after one, s before a stop, nasal, l or w ("sball" is not, "stable" is),
// and s, z, t or d after a consonant, as plurals and past tenses end.
bool can_begin(const std::string& added, const std::string& first) {
  static const std::vector<std::string> after_s = {"p", "t", "k", "m", "n", "l", "w"};
  return is_vowel(first) ||
         (added == "s" && std::find(after_s.begin(), after_s.end(), first) != after_s.end());
}
bool can_end(const std::string& last, const std::string& added) {
  return (is_vowel(last) && added != "h" && added != "w" && added != "j") ||
         (added != last && (added == "s" || added == "z" || added == "t" || added == "d"));
}

// Every single-sound edit of `word`, in no particular order.
std::vector<Candidate> single_edits(const Candidate& word) {
  std::vector<Candidate> out;
  const auto& s = word.sounds;
  for (size_t i = 0; i < s.size(); ++i) {
    for (const std::string& other : is_vowel(s[i]) ? vowels() : consonants())
      if (other != s[i]) {
        Candidate c = word;
        c.sounds[i] = other;
        out.push_back(std::move(c));
      }
    if (!is_vowel(s[i]) && s.size() >= 3) {
      Candidate c = word;
      c.sounds.erase(c.sounds.begin() + static_cast<std::ptrdiff_t>(i));
      if (i < c.stressed) --c.stressed;
      out.push_back(std::move(c));
    }
  }
  for (const std::string& added : consonants()) {
    if (can_begin(added, s.front())) {
      Candidate c = word;
      c.sounds.insert(c.sounds.begin(), added);
      ++c.stressed;
      out.push_back(std::move(c));
    }
    if (can_end(s.back(), added)) {
      Candidate c = word;
      c.sounds.push_back(added);
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::string phoneme_input(const Candidate& c) {
  std::string text;
  for (size_t i = 0; i < c.sounds.size(); ++i) text += (i == c.stressed ? "'" : "") + c.sounds[i];
  return text;
}

// FNV-1a: a seed that is the same on every machine, unlike std::hash.
uint32_t seed_of(const std::string& word) {
  uint32_t h = 2166136261u;
  for (const unsigned char ch : word) h = (h ^ ch) * 16777619u;
  return h;
}

[[noreturn]] void refuse(const std::filesystem::path& path, int line, const std::string& why) {
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + why +
                           "; each line is \"near-WORD-K PHONEMES\" (remove the file and "
                           "speech_corpus --near-words writes it again)");
}

}  // namespace

bool is_near_word(const std::string& label) {
  return label.rfind(kPrefix, 0) == 0;
}

bool is_vowel(const std::string& phoneme) {
  return !phoneme.empty() && std::string("aeiouAEIOUV03@").find(phoneme[0]) != std::string::npos;
}

std::vector<std::string> sounds_of(const PhonemeAlignment& said) {
  std::vector<std::string> sounds;
  for (const PhonemeSpan& span : said)
    if (span.name[0] != '_') sounds.push_back(span.name);
  return sounds;
}

std::vector<NearWord> near_words(const std::string& word, const PhonemeAlignment& said,
                                 const std::vector<std::vector<std::string>>& vocabulary_sounds,
                                 int count) {
  Candidate original;
  double longest = -1;
  for (const PhonemeSpan& span : said) {
    if (span.name[0] == '_') continue;
    if (is_vowel(span.name) && span.end - span.begin > longest)
      longest = span.end - span.begin, original.stressed = original.sounds.size();
    original.sounds.push_back(span.name);
  }
  if (longest < 0)
    throw std::invalid_argument("'" + word + "' was said without a vowel; no near words");
  std::vector<Candidate> edits = single_edits(original);
  std::mt19937 rng(seed_of(word));
  std::shuffle(edits.begin(), edits.end(), rng);
  std::vector<NearWord> out;
  std::vector<std::vector<std::string>> taken = vocabulary_sounds;
  for (const Candidate& c : edits) {
    if (static_cast<int>(out.size()) == count) break;
    if (std::find(taken.begin(), taken.end(), c.sounds) != taken.end()) continue;
    taken.push_back(c.sounds);
    out.push_back({kPrefix + word + "-" + std::to_string(out.size() + 1), phoneme_input(c)});
  }
  if (static_cast<int>(out.size()) < count)
    throw std::invalid_argument("'" + word + "' has only " + std::to_string(out.size()) +
                                " near words, not " + std::to_string(count));
  return out;
}

void write_near_words(const std::filesystem::path& path, const std::vector<NearWord>& words) {
  std::ostringstream text;
  for (const NearWord& w : words) text << w.label << ' ' << w.phonemes << '\n';
  write_text_atomically(path, text.str(), "near words");
}

std::vector<NearWord> read_near_words(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the near words");
  std::vector<NearWord> words;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    NearWord w;
    std::string extra;
    if (!(fields >> w.label >> w.phonemes) || (fields >> extra))
      refuse(path, number, "not two fields");
    if (!is_near_word(w.label) || w.label.size() <= sizeof kPrefix)
      refuse(path, number, "'" + w.label + "' is not a near word's label");
    if (w.phonemes.find_first_of("[]") != std::string::npos)
      refuse(path, number, "phonemes without [[ ]]");
    for (const NearWord& before : words)
      if (before.label == w.label) refuse(path, number, "'" + w.label + "' is listed twice");
    words.push_back(std::move(w));
  }
  if (words.empty()) refuse(path, number, "no near word in the file");
  return words;
}

}  // namespace cubsim::speech
