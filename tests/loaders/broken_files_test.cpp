// Every file under broken/ states, on its first line, the message loading it must give.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "robot_model.hpp"
#include "test_paths.hpp"
#include "world_spec.hpp"

namespace cubsim::host {
namespace {

namespace fs = std::filesystem;

struct BrokenFile {
  fs::path path;
  std::string expected;
};

// Names the file in gtest's messages instead of dumping its bytes.
void PrintTo(const BrokenFile& file, std::ostream* out) {
  *out << file.path.filename();
}

bool is_world(const fs::path& path) {
  return path.string().ends_with(".world.xml");
}

std::vector<BrokenFile> broken_files() {
  std::vector<BrokenFile> files;
  const std::regex expect_line(R"(<!-- expect: (.*) -->)");
  for (const auto& entry : fs::directory_iterator(test::loaders_dir() / "broken")) {
    const fs::path& path = entry.path();
    if (path.extension() != ".urdf" && !is_world(path)) continue;
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    std::smatch match;
    files.push_back({path, std::regex_search(first, match, expect_line) ? match[1].str() : ""});
  }
  std::sort(files.begin(), files.end(),
            [](const BrokenFile& a, const BrokenFile& b) { return a.path < b.path; });
  return files;
}

std::string load_error_of(const fs::path& path) {
  try {
    if (is_world(path)) {
      load_world(path);
    } else {
      load_urdf(path);
    }
  } catch (const LoadError& error) {
    return error.what();
  }
  return "";
}

class BrokenFiles : public ::testing::TestWithParam<BrokenFile> {};

TEST_P(BrokenFiles, GiveTheirFileLineMessage) {
  const BrokenFile& file = GetParam();
  ASSERT_FALSE(file.expected.empty()) << file.path << " lacks <!-- expect: ... --> on line 1";
  const std::string message = load_error_of(file.path);
  ASSERT_FALSE(message.empty()) << file.path << " loaded without error";
  EXPECT_TRUE(std::regex_search(message, std::regex(R"(^[^:]+:[0-9]+: )")))
      << "no file:line: prefix in: " << message;
  EXPECT_NE(message.find(file.expected), std::string::npos)
      << "expected: " << file.expected << "\n  actual: " << message;
}

TEST(BrokenFileSuite, HasAtLeastTwentyFourFiles) {
  EXPECT_GE(broken_files().size(), 24u);
}

INSTANTIATE_TEST_SUITE_P(Loaders, BrokenFiles, ::testing::ValuesIn(broken_files()),
                         [](const ::testing::TestParamInfo<BrokenFile>& info) {
                           std::string name = info.param.path.filename().string();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace cubsim::host
