#include "app/cli/arg_parser.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/util/error.h"

namespace rivage::cli {
namespace {

bool Parse(ArgParser& p, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return p.Parse(static_cast<int>(argv.size()), argv.data());
}

ArgParser MakeParser() {
  ArgParser p("demo A", "summary");
  p.AddPositional("A", "first");
  p.AddFlag("json", "json output");
  p.AddOption("size", "WxH", "size", "320x240");
  p.AddOption("step", "N", "frame step", "1");
  return p;
}

TEST(ArgParser, ParsesFlagsOptionsAndPositionals) {
  ArgParser p = MakeParser();
  ASSERT_TRUE(Parse(p, {"dir", "--json", "--size", "44x30", "--step=3"}));
  EXPECT_TRUE(p.Flag("json"));
  EXPECT_EQ(p.Get("size"), "44x30");
  EXPECT_EQ(p.GetInt("step"), 3);
  EXPECT_EQ(p.positional().at(0), "dir");
}

TEST(ArgParser, DefaultsApply) {
  ArgParser p = MakeParser();
  ASSERT_TRUE(Parse(p, {"dir"}));
  EXPECT_FALSE(p.Flag("json"));
  EXPECT_EQ(p.Get("size"), "320x240");
}

TEST(ArgParser, UsageErrorsSayWhat) {
  ArgParser p1 = MakeParser();
  EXPECT_FALSE(Parse(p1, {"dir", "--bogus"}));
  EXPECT_EQ(p1.error(), "unknown option --bogus");
  ArgParser p2 = MakeParser();
  EXPECT_FALSE(Parse(p2, {}));
  EXPECT_EQ(p2.error(), "missing argument A");
  ArgParser p3 = MakeParser();
  EXPECT_FALSE(Parse(p3, {"dir", "--size"}));
  EXPECT_NE(p3.error().find("needs a value"), std::string::npos);
  ArgParser p4 = MakeParser();
  ASSERT_TRUE(Parse(p4, {"dir", "--step", "x"}));
  EXPECT_THROW(p4.GetInt("step"), Error);
}

TEST(ArgParser, NumbersAreRangeCheckedNeverWrapped) {
  ArgParser p = MakeParser();
  p.AddOption("seed", "N", "seed", "1");
  p.AddOption("fps", "F", "fps", "1");
  ASSERT_TRUE(
      Parse(p, {"dir", "--step", "4294967297", "--seed", "99999999999999999999", "--fps", "nan"}));
  auto message = [&](auto&& get) {
    try {
      get();
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no UsageError");
  };
  // 2^32 + 1 once became 1 through a cast to int.
  EXPECT_EQ(message([&] { p.GetInt("step"); }),
            "option --step: 4294967297 is out of range [-2147483648, 2147483647]");
  EXPECT_EQ(message([&] { p.GetInt("step", 0, 100); }),
            "option --step: 4294967297 is out of range [0, 100]");
  EXPECT_EQ(message([&] { p.GetInt64("seed", 0, 4294967295LL); }),
            "option --seed: '99999999999999999999' is out of range [0, 4294967295]");
  EXPECT_EQ(message([&] { p.GetDouble("fps"); }), "option --fps: 'nan' is not a number");
  ArgParser q = MakeParser();
  ASSERT_TRUE(Parse(q, {"dir", "--step", "1e-18"}));
  EXPECT_EQ(message([&] { q.GetDouble("step", 1e-3, 10); }),
            "option --step: 1e-18 is out of range [0.001, 10]");
  EXPECT_EQ(message([&] { q.GetInt("step"); }), "option --step: '1e-18' is not an integer");
  ArgParser r = MakeParser();
  ASSERT_TRUE(Parse(r, {"dir", "--step", "-3"}));
  EXPECT_EQ(r.GetInt("step", -5, 5), -3);
  EXPECT_DOUBLE_EQ(r.GetDouble("step", -5, 5), -3.0);
}

TEST(ArgParser, GuardedCommandsMapErrorsToExitCodes) {
  auto usage = [](int, char**) -> int { throw UsageError("option --x: bad"); };
  auto failure = [](int, char**) -> int { throw Error("x.csv: cannot open"); };
  auto cancelled = [](int, char**) -> int { throw Cancelled(); };
  EXPECT_EQ(RunGuarded("t", usage, 0, nullptr), kExitUsage);
  EXPECT_EQ(RunGuarded("t", failure, 0, nullptr), kExitFailure);
  EXPECT_EQ(RunGuarded("t", cancelled, 0, nullptr), kExitCancelled);
  struct Opts {
    void Check() const { throw Error("SIFT Flow: pyramid_levels must be in [1, 8]"); }
  };
  EXPECT_THROW(CheckOptions(Opts()), UsageError);
}

TEST(ArgParser, HelpIsNotAnError) {
  ArgParser p = MakeParser();
  EXPECT_FALSE(Parse(p, {"--help"}));
  EXPECT_TRUE(p.help_requested());
  EXPECT_NE(p.Usage().find("--size WxH"), std::string::npos);
}

TEST(ArgParser, ARepeatedPositionalTakesTheRest) {
  ArgParser p("project create P DIR", "summary");
  p.AddPositional("P", "project");
  p.AddPositional("DIR", "folders", true, true);
  ASSERT_TRUE(Parse(p, {"p.rivage", "a", "b", "c"}));
  EXPECT_EQ(p.positional().size(), 4u);
  EXPECT_EQ(p.positional()[3], "c");
  EXPECT_NE(p.Usage().find("usage: rivage-cli project create P DIR..."), std::string::npos)
      << p.Usage();
  ArgParser q("project create P DIR", "summary");
  q.AddPositional("P", "project");
  q.AddPositional("DIR", "folders", true, true);
  EXPECT_FALSE(Parse(q, {"p.rivage"}));
  EXPECT_EQ(q.error(), "missing argument DIR");
}

}  // namespace
}  // namespace rivage::cli
