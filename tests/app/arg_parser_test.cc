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
