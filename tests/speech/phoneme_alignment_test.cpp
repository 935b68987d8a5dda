// The corpus's phoneme alignments (.phonemes files): written and read back, looked up by time,
// and broken files refused naming the file, the line and what is wrong.
#include "speech/phoneme_alignment.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "broken_text_file.hpp"

namespace {

using cubsim::speech::PhonemeAlignment;
using cubsim::speech::PhonemeSpan;

std::filesystem::path scratch(const std::string& name) {
  return cubsim::speech::testing::scratch_file("cubsim_phoneme_alignment_test", name);
}

std::filesystem::path file_with(const std::string& name, const std::string& text) {
  const auto path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

// The error reading `text`, or "" when it was read.
std::string refusal(const std::string& text) {
  try {
    cubsim::speech::read_alignment(file_with("broken.phonemes", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PhonemeAlignment, IsWrittenAndReadBackShiftedByTheQuietBeforeTheWord) {
  const PhonemeAlignment said = {{0.012, 0.033, "g"},
                                 {0.033, 0.111, "r"},
                                 {0.111, 0.259, "i:"},
                                 {0.259, 0.362, "n"},
                                 {0.362, 0.369, "_:"}};
  const auto path = scratch("green__en-gb+m1-s160-p50.phonemes");
  cubsim::speech::write_alignment(path, cubsim::speech::shifted(said, 0.3));
  const PhonemeAlignment read = cubsim::speech::read_alignment(path);
  ASSERT_EQ(read.size(), said.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].name, said[i].name);
    EXPECT_NEAR(read[i].begin, said[i].begin + 0.3, 1e-6);
    EXPECT_NEAR(read[i].end, said[i].end + 0.3, 1e-6);
  }
  EXPECT_EQ(cubsim::speech::alignment_path("/c/green__en-gb+m1-s160-p50.wav"),
            std::filesystem::path("/c/green__en-gb+m1-s160-p50.phonemes"));
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& item : std::filesystem::directory_iterator(path.parent_path()))
    files += item.path().filename().string().find(".tmp-") != std::string::npos;
  EXPECT_EQ(files, 0);
}

TEST(PhonemeAlignment, NamesThePhonemeSaidAtATime) {
  const PhonemeAlignment a = {{0.3, 0.4, "b"}, {0.4, 0.6, "0"}, {0.7, 0.8, "t"}};
  EXPECT_EQ(cubsim::speech::phoneme_at(a, 0.35), "b");
  EXPECT_EQ(cubsim::speech::phoneme_at(a, 0.4), "0");
  EXPECT_EQ(cubsim::speech::phoneme_at(a, 0.65), "");  // between phonemes
  EXPECT_EQ(cubsim::speech::phoneme_at(a, 0.1), "");   // before the first
  EXPECT_EQ(cubsim::speech::phoneme_at(a, 0.8), "");   // at the last one's end
  EXPECT_EQ(cubsim::speech::phoneme_at({}, 0.5), "");
}

TEST(PhonemeAlignment, ReadsCommentsAndBlankLines) {
  EXPECT_EQ(refusal("# espeak-ng\n\n0.1 0.2 g\n0.2 0.3 i:\n"), "");
}

TEST(PhonemeAlignment, RefusesABrokenFileNamingItsLineAndWhatIsWrong) {
  cubsim::speech::testing::expect_each_refused(
      scratch("broken.phonemes"),
      {{"0.1 0.2\n", ":1:", "three fields"},
       {"0.1 0.2 g\n0.2 0.3 i: extra\n", ":2:", "three fields"},
       {"0.1 abc g\n", ":1:", "'abc' is not a time"},
       {"0.1 0.2x g\n", ":1:", "'0.2x' is not a time"},
       {"-0.1 0.2 g\n", ":1:", "'-0.1' is not a time"},
       {"0.1 nan g\n", ":1:", "'nan' is not a time"},
       {"0.3 0.2 g\n", ":1:", "ends before it begins"},
       {"0.1 0.3 g\n0.2 0.4 r\n", ":2:", "begins before the one above ends"},
       {"", ":0:", "no phoneme"},
       {"# only a comment\n", ":1:", "no phoneme"}},
      [](const std::filesystem::path& path) { cubsim::speech::read_alignment(path); },
      {"speech_corpus"});
  try {
    cubsim::speech::read_alignment(scratch("missing.phonemes"));
    FAIL() << "a missing alignment was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.phonemes: no phoneme alignment"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
