// A check the corpus's text-file readers share: each broken text, written to a scratch file,
// is refused with an error naming the file, the line and what is wrong.
#ifndef CUBSIM_TESTS_SPEECH_BROKEN_TEXT_FILE_HPP
#define CUBSIM_TESTS_SPEECH_BROKEN_TEXT_FILE_HPP

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cubsim::speech::testing {

struct BrokenText {
  std::string text;
  std::string line;  // ":N:", after the file's name in the error
  std::string why;   // part of the error saying what is wrong
};

// A scratch file of `name` in a folder of its own under the system's temporary folder, one per
// test: ctest runs each test as a process of its own, several at once.
inline std::filesystem::path scratch_file(const std::string& folder, const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto path = std::filesystem::temp_directory_path() / folder /
                    (test ? std::string(test->test_suite_name()) + "." + test->name() : "");
  std::filesystem::create_directories(path);
  return path / name;
}

// `read(path)` must throw std::runtime_error for each text, naming `file`'s name with the
// line, the reason, and every one of `also` (e.g. how to mend the file).
template <typename Read>
void expect_each_refused(const std::filesystem::path& file, const std::vector<BrokenText>& broken,
                         Read read, const std::vector<std::string>& also = {}) {
  const std::string name = file.filename().string();
  for (const BrokenText& b : broken) {
    std::ofstream(file) << b.text;
    try {
      read(file);
      ADD_FAILURE() << "read: " << b.text;
    } catch (const std::runtime_error& e) {
      const std::string error = e.what();
      EXPECT_NE(error.find(name + b.line), std::string::npos) << b.text << " -> " << error;
      EXPECT_NE(error.find(b.why), std::string::npos) << b.text << " -> " << error;
      for (const std::string& part : also)
        EXPECT_NE(error.find(part), std::string::npos) << b.text << " -> " << error;
    }
  }
}

}  // namespace cubsim::speech::testing

#endif  // CUBSIM_TESTS_SPEECH_BROKEN_TEXT_FILE_HPP
