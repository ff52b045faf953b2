// The readers' shared field splitting and number parsing (core/src/text/tokens.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "text/tokens.hpp"

using namespace gaittrust::io::detail;

namespace {

std::string joined(const std::vector<std::string_view>& f) {
  std::string out;
  for (auto s : f) {
    out += '[';  // piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + std::string&&
    out += s;
    out += ']';
  }
  return out;
}

}  // namespace

TEST(Tokens, SplitsOnWhiteSpaceAndCommasByDefault) {
  EXPECT_EQ(joined(split_fields("  1, 2\t3 ,,4\r")), "[1][2][3][4]");
  EXPECT_EQ(joined(split_fields("")), "");
  EXPECT_EQ(joined(split_fields(" \t,\r")), "");
  EXPECT_EQ(joined(split_fields("id,timestamp_s")), "[id][timestamp_s]");
}

TEST(Tokens, WhiteSpaceOnlyKeepsCommasInFields) {
  EXPECT_EQ(joined(split_fields("VERTEX_SE3:QUAT 1 0,5\r", Separators::white_space)),
            "[VERTEX_SE3:QUAT][1][0,5]");
  std::vector<std::string_view> reused{"stale"};
  split_fields("a b", reused, Separators::white_space);
  EXPECT_EQ(joined(reused), "[a][b]");
}

TEST(Tokens, TrimRemovesWhiteSpaceAtBothEnds) {
  EXPECT_EQ(trim(" \t 1.5 \r"), "1.5");
  EXPECT_EQ(trim("a b"), "a b");
  EXPECT_EQ(trim(" \r"), "");
}

TEST(Tokens, ParseFiniteReadsTheWholeTokenOnly) {
  double v = -7.0;
  EXPECT_TRUE(parse_finite("1.5e-3", v));
  EXPECT_DOUBLE_EQ(v, 1.5e-3);
  EXPECT_TRUE(parse_finite("-2", v));
  EXPECT_DOUBLE_EQ(v, -2.0);
  for (const char* bad : {"", "+1", " 1", "1 ", "1x", "1,5", "inf", "-inf", "nan", "1e999", "x"}) {
    v = 42.0;
    EXPECT_FALSE(parse_finite(bad, v)) << bad;
    EXPECT_EQ(v, 42.0) << "a rejected token leaves the output alone: " << bad;
  }
}

TEST(Tokens, ParseNumberAlsoReadsInfAndNan) {
  double v = 0.0;
  EXPECT_TRUE(parse_number("inf", v));
  EXPECT_EQ(v, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(parse_number("nan", v));
  EXPECT_TRUE(std::isnan(v));
  EXPECT_FALSE(parse_number("1e999", v));
  EXPECT_FALSE(parse_number("+1", v));
}

TEST(Tokens, ParseIntegerRejectsFractionsSignsAndOverflow) {
  long long v = 0;
  EXPECT_TRUE(parse_integer("9223372036854775807", v));
  EXPECT_EQ(v, std::numeric_limits<long long>::max());
  EXPECT_TRUE(parse_integer("-12", v));
  EXPECT_EQ(v, -12);
  for (const char* bad : {"", "+1", "1.0", "1e3", "9223372036854775808", " 1", "1 ", "0x10"}) {
    v = 5;
    EXPECT_FALSE(parse_integer(bad, v)) << bad;
    EXPECT_EQ(v, 5) << bad;
  }
}
