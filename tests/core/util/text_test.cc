#include "core/util/text.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rivage {
namespace {

TEST(ParseDouble, AcceptsWholeFieldsOnly) {
  EXPECT_DOUBLE_EQ(*ParseDouble(" 5783.000000 "), 5783.0);
  EXPECT_DOUBLE_EQ(*ParseDouble("-1.921033"), -1.921033);
  EXPECT_DOUBLE_EQ(*ParseDouble("+2e3"), 2000.0);
  EXPECT_FALSE(ParseDouble("not-a-number"));
  EXPECT_FALSE(ParseDouble("1.5x"));
  EXPECT_FALSE(ParseDouble(""));
  EXPECT_FALSE(ParseDouble("1e999"));
  EXPECT_TRUE(std::isnan(*ParseDouble("nan")));
}

TEST(ParseInteger, RejectsFractions) {
  EXPECT_EQ(*ParseInteger("0783"), 783);
  EXPECT_FALSE(ParseInteger("7.5"));
}

TEST(SplitFields, KeepsEmptyFieldsAndTrims) {
  std::vector<std::string_view> f;
  SplitFields(" a, b ,,c", ',', &f);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], "a");
  EXPECT_EQ(f[1], "b");
  EXPECT_EQ(f[2], "");
  EXPECT_EQ(f[3], "c");
}

TEST(StringPrintf, Formats) { EXPECT_EQ(StringPrintf("%04d/%s", 5, "x"), "0005/x"); }

}  // namespace
}  // namespace rivage

namespace rivage {
namespace {

TEST(ForEachLine, NumbersLinesAndStripsLineEnds) {
  std::vector<std::pair<int, std::string>> seen;
  ForEachLine("a\r\n\nb\nlast",
              [&](std::string_view line, int n) { seen.emplace_back(n, std::string(line)); });
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0], std::make_pair(1, std::string("a")));
  EXPECT_EQ(seen[1], std::make_pair(2, std::string("")));
  EXPECT_EQ(seen[2], std::make_pair(3, std::string("b")));
  EXPECT_EQ(seen[3], std::make_pair(4, std::string("last")));
  int calls = 0;
  ForEachLine("", [&](std::string_view, int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace rivage
