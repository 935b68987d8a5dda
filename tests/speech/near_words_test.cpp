// Near words (near_words.hpp): fillers one sound from a word of the vocabulary, made the same
// way every time, and their index read back or refused naming the file and the line.
#include "speech/near_words.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "broken_text_file.hpp"

namespace {

using cubsim::speech::NearWord;
using cubsim::speech::PhonemeAlignment;

// "green" as espeak-ng says it: the vowel longest, a pause at the end.
const PhonemeAlignment kGreen = {{0.31, 0.33, "g"},
                                 {0.33, 0.42, "r"},
                                 {0.42, 0.59, "i:"},
                                 {0.59, 0.72, "n"},
                                 {0.72, 0.73, "_:"}};

// The sounds of a near word's phoneme input, read greedily (longest name first) from the sounds
// a near word may have; the stress mark apart.
std::vector<std::string> sounds_in(std::string phonemes, size_t& stress_marks) {
  const std::vector<std::string> names = {"i:", "A:", "O:", "u:", "3:", "eI", "aI", "OI", "oU",
                                          "aU", "a",  "E",  "I",  "0",  "U",  "V",  "p",  "b",
                                          "t",  "d",  "k",  "g",  "f",  "v",  "s",  "z",  "S",
                                          "m",  "n",  "l",  "r",  "w",  "j",  "h",  "T"};
  stress_marks = static_cast<size_t>(std::count(phonemes.begin(), phonemes.end(), '\''));
  phonemes.erase(std::remove(phonemes.begin(), phonemes.end(), '\''), phonemes.end());
  std::vector<std::string> sounds;
  for (size_t at = 0; at < phonemes.size();) {
    std::string best;
    for (const std::string& name : names)
      if (phonemes.compare(at, name.size(), name) == 0 && name.size() > best.size()) best = name;
    if (best.empty()) return {};
    sounds.push_back(best);
    at += best.size();
  }
  return sounds;
}

// Single-sound edits: a substitution, a deletion or an insertion.
bool one_sound_apart(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a.size() == b.size()) {
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
    return differ == 1;
  }
  const auto& longer = a.size() > b.size() ? a : b;
  const auto& shorter = a.size() > b.size() ? b : a;
  if (longer.size() != shorter.size() + 1) return false;
  for (size_t skip = 0; skip < longer.size(); ++skip) {
    std::vector<std::string> without = longer;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(skip));
    if (without == shorter) return true;
  }
  return false;
}

TEST(NearWords, AreEachOneSoundFromTheirWordAndStressed) {
  const std::vector<std::string> green = {"g", "r", "i:", "n"};
  const std::vector<std::string> grin = {"g", "r", "I", "n"};  // as if a word of the vocabulary
  const auto near = cubsim::speech::near_words("green", kGreen, {green, grin}, 12);
  ASSERT_EQ(near.size(), 12u);
  std::set<std::vector<std::string>> heard;
  for (size_t k = 0; k < near.size(); ++k) {
    EXPECT_EQ(near[k].label, "near-green-" + std::to_string(k + 1));
    EXPECT_TRUE(cubsim::speech::is_near_word(near[k].label));
    size_t marks = 0;
    const auto sounds = sounds_in(near[k].phonemes, marks);
    EXPECT_EQ(marks, 1u) << near[k].phonemes;
    EXPECT_TRUE(one_sound_apart(sounds, green)) << near[k].phonemes;
    EXPECT_NE(sounds, grin) << "a near word sounds as a word of the vocabulary";
    EXPECT_TRUE(heard.insert(sounds).second) << near[k].phonemes << " twice";
  }
  // The same every time, and another word's are others.
  EXPECT_EQ(near, cubsim::speech::near_words("green", kGreen, {green, grin}, 12));
  EXPECT_EQ(cubsim::speech::sounds_of(kGreen), green);
}

TEST(NearWords, RefuseAWordWithoutAVowelOrTooManyAsked) {
  EXPECT_THROW(cubsim::speech::near_words("hm", {{0.3, 0.4, "h"}, {0.4, 0.5, "m"}}, {}, 2),
               std::invalid_argument);
  try {
    cubsim::speech::near_words("green", kGreen, {}, 100000);
    FAIL() << "100000 near words of green were made";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'green' has only"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(cubsim::speech::is_vowel("@L"));
  EXPECT_TRUE(cubsim::speech::is_vowel("0"));
  EXPECT_FALSE(cubsim::speech::is_vowel("tS"));
  EXPECT_FALSE(cubsim::speech::is_near_word("green"));
}

std::filesystem::path index_file() {
  return cubsim::speech::testing::scratch_file("cubsim_near_words_test", "near_words.txt");
}

TEST(NearWords, TheirIndexIsReadBackAsWritten) {
  const std::vector<NearWord> words = {{"near-green-1", "gr'In"}, {"near-green-2", "tr'i:n"}};
  const auto path = index_file();
  cubsim::speech::write_near_words(path, words);
  EXPECT_EQ(cubsim::speech::read_near_words(path), words);
}

TEST(NearWords, ABrokenIndexIsRefusedNamingItsLine) {
  cubsim::speech::testing::expect_each_refused(
      index_file(),
      {{"near-green-1\n", ":1:", "not two fields"},
       {"near-green-1 gr'In x\n", ":1:", "not two fields"},
       {"near-green-1 gr'In\ngreen gr'i:n\n", ":2:", "not a near word's label"},
       {"near-green-1 [[gr'In]]\n", ":1:", "without [[ ]]"},
       {"near-green-1 gr'In\nnear-green-1 gr'En\n", ":2:", "listed twice"},
       {"\n", ":1:", "no near word"}},
      [](const std::filesystem::path& path) { cubsim::speech::read_near_words(path); },
      {"speech_corpus --near-words"});
}

}  // namespace
