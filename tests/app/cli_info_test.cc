// rivage-cli info, run as a user would: exit codes, JSON contract and error messages.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::BinaryPath;
using testing::RunProcess;
using testing::TempDir;

std::string Cli() { return BinaryPath("rivage-cli"); }

TEST(CliInfo, SampleSurveyJson) {
  const auto r = RunProcess(Cli() + " info " + testing::SymphonySample() + " --json 2>/dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"id\": \"140106\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"frames\": 421,"), std::string::npos);
  EXPECT_NE(r.output.find("\"images_found\": 7,"), std::string::npos);
  EXPECT_NE(r.output.find("\"images_missing\": 414,"), std::string::npos);
  EXPECT_NE(r.output.find("\"errors\": []"), std::string::npos);
}

TEST(CliInfo, FrameListHasPoseAndViewDirection) {
  const auto r = RunProcess(Cli() + " info " + testing::SymphonySample() + " --json --frames");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("\"frame_list\": ["), std::string::npos);
  EXPECT_NE(r.output.find("\"seq\": 5783,"), std::string::npos);
  EXPECT_NE(r.output.find("\"view_dir\": ["), std::string::npos);
  EXPECT_NE(r.output.find("\"flags\": \"image_missing\""), std::string::npos);
}

TEST(CliInfo, MalformedCsvExitsOneAndNamesLines) {
  TempDir dir;
  dir.Write("140107/image_auxilliary.csv",
            "%t_sec,seq,x,y,theta,pan,tilt,fx,fy,cx,cy,width,height,omega,battery,rc\n"
            "1.0,1.0,296869.3,5442697.5,-1.9,1.569978,0.199948,759.3,690.4,370.9,250.9,704,480,0."
            "01,15.6,1\n"
            "2.0,2.0,296869.3\n");
  const auto r = RunProcess(Cli() + " info " + (dir / "140107"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("image_auxilliary.csv:3: error: expected 14 to 16"), std::string::npos)
      << r.output;
}

TEST(CliInfo, MissingFolderIsAFailureNotACrash) {
  const auto r = RunProcess(Cli() + " info /nonexistent/140106");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/140106"), std::string::npos);
}

TEST(Cli, UsageAndHelp) {
  EXPECT_EQ(RunProcess(Cli() + " --help").exit_code, 0);
  EXPECT_EQ(RunProcess(Cli() + " info --help").exit_code, 0);
  EXPECT_EQ(RunProcess(Cli() + " info").exit_code, 2);
  EXPECT_EQ(RunProcess(Cli() + " info x --nope").exit_code, 2);
  const auto r = RunProcess(Cli() + " frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos);
}

}  // namespace
}  // namespace rivage
