#include "xml_reading.hpp"

#include <gtest/gtest.h>

namespace cubsim::host {
namespace {

TEST(ParseNumbers, ReadsWhitespaceSeparatedFiniteNumbers) {
  const ParsedNumbers parsed = parse_numbers("  1e-5\t+2 -0.25\n3 ");
  EXPECT_TRUE(parsed.problem.empty()) << parsed.problem;
  EXPECT_EQ(parsed.values, (std::vector<double>{1e-5, 2, -0.25, 3}));
  EXPECT_TRUE(parse_numbers("").values.empty());
}

TEST(ParseNumbers, ExplainsWhatIsWrong) {
  EXPECT_EQ(parse_numbers("1.0 abc").problem, "'abc' is not a number");
  EXPECT_EQ(parse_numbers("1,2").problem, "'1,2' is not a number");
  EXPECT_EQ(parse_numbers("0.5x").problem, "'0.5x' is not a number");
  EXPECT_EQ(parse_numbers("inf").problem, "'inf' is not a finite number");
  EXPECT_EQ(parse_numbers("1 NaN").problem, "'NaN' is not a finite number");
  EXPECT_EQ(parse_numbers("+").problem, "'+' is not a number");
}

}  // namespace
}  // namespace cubsim::host
