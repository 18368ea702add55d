// rivage-cli project create|info, run as a user would: exit codes, JSON keys, error messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::BinaryPath;
using testing::RunProcess;
using testing::TempDir;

std::string Cli() { return BinaryPath("rivage-cli"); }

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A folder holding the Symphony sample twice (as two dated surveys) and a broken survey.
std::string MakeDataset(const TempDir& dir) {
  const std::string data = dir / "data";
  std::filesystem::create_directories(data);
  for (const char* id : {"140106", "140120"}) {
    std::filesystem::copy(testing::SymphonySample(), data + "/" + id,
                          std::filesystem::copy_options::recursive);
  }
  dir.Write("data/140203/image_auxilliary.csv", "%t_sec,seq\n");
  return data;
}

TEST(CliProject, CreateImportsEverySurveyAndNamesTheBrokenOne) {
  TempDir dir;
  const std::string data = MakeDataset(dir);
  const std::string p = dir / "p.rivage";
  const auto r = RunProcess(Cli() + " project create " + p + " " + data + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // one survey rejected
  EXPECT_NE(r.output.find("\"imported\": [\n    \"140106\",\n    \"140120\"\n  ]"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("not imported: " + data + "/140203: survey 140203 has no frame (" + data +
                          "/140203/image_auxilliary.csv: error: no data rows)"),
            std::string::npos)
      << r.output;

  const auto info = RunProcess(Cli() + " project info " + p + " --json 2>/dev/null");
  EXPECT_EQ(info.exit_code, 0) << info.output;
  for (const char* key : {"\"schema\": 1,", "\"surveys\": [", "\"comparisons\": []",
                          "\"pairs\": 0,", "\"precise\": 0,", "\"coarse\": 0,", "\"misaligned\": 0",
                          "\"id\": \"140120\"", "\"frames\": 421,"}) {
    EXPECT_NE(info.output.find(key), std::string::npos) << key << "\n" << info.output;
  }
  // Adding the same folder again updates, never duplicates.
  const auto again = RunProcess(Cli() + " project create " + p + " " + data + "/140106");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  const auto text = RunProcess(Cli() + " project info " + p);
  EXPECT_NE(text.output.find("surveys      2"), std::string::npos) << text.output;
}

TEST(CliProject, InfoOnARandomFileExitsThreeAndLeavesItAlone) {
  TempDir dir;
  const std::string bad = dir / "bad.rivage";
  {
    std::mt19937 random(11);
    std::ofstream out(bad, std::ios::binary);
    for (int i = 0; i < 65536; ++i) out.put(static_cast<char>(random()));
  }
  const std::string before = ReadBytes(bad);
  const auto r = RunProcess(Cli() + " project info " + bad + " --json");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("rivage-cli project: error: " + bad + ": not a Rivage project"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(ReadBytes(bad), before);
  const auto missing = RunProcess(Cli() + " project info " + dir / "none.rivage");
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.output.find("no such project file"), std::string::npos) << missing.output;
}

TEST(CliProject, UsageErrors) {
  EXPECT_EQ(RunProcess(Cli() + " project").exit_code, 2);
  EXPECT_EQ(RunProcess(Cli() + " project frobnicate").exit_code, 2);
  const auto r = RunProcess(Cli() + " project create only.rivage");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("missing argument SURVEY_OR_DIR"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("usage: rivage-cli project create P.rivage SURVEY_OR_DIR..."),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace rivage
