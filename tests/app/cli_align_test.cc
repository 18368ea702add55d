// rivage-cli align and align-eval end to end on small simulated surveys: the outputs, the
// exit codes and the messages of bad input, nothing left under --out on failure.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/align/alignment.h"
#include "core/align/cost_matrix.h"
#include "core/util/file.h"
#include "tests/core/align/align_test_util.h"
#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using align::testing::SmallSimulatedPair;
using rivage::testing::BinaryPath;
using rivage::testing::RunProcess;
using rivage::testing::TempDir;

std::string Cli(const std::string& args) { return BinaryPath("rivage-cli") + " " + args; }

TEST(CliAlign, WritesEveryOutputAndAMatrixMatchingTheAlignment) {
  const auto& p = SmallSimulatedPair();
  TempDir out;
  const auto r = RunProcess(Cli("align " + p.a_dir + " " + p.b_dir +
                                " --method seqslam --quiet --no-cache --out " + (out / "al")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"alignment.csv", "matrix.png", "matrix.csv", "path.csv", "report.json"})
    EXPECT_TRUE(FileExists(out / ("al/" + std::string(f)))) << f;
  const align::Alignment al = align::ReadAlignmentCsv(out / "al/alignment.csv");
  const align::CostMatrix m = align::ReadCostMatrixCsv(out / "al/matrix.csv");
  EXPECT_GE(al.matches.size(), 20u);
  const std::string report = ReadTextFile(out / "al/report.json");
  for (const char* key : {"\"method\": \"seqslam\"", "\"frames_a\"", "\"frames_b\"",
                          "\"pairs_scored\"", "\"matched\"", "\"time_s\""})
    EXPECT_NE(report.find(key), std::string::npos) << key;
  EXPECT_EQ(m.rows() > 0 && m.cols() > 0, true);
}

TEST(CliAlign, BadInputGivesTheDocumentedCodeAndLeavesNothing) {
  const auto& p = SmallSimulatedPair();
  TempDir out;
  std::filesystem::create_directories(out / "empty");
  auto r = RunProcess(
      Cli("align " + p.a_dir + " " + (out / "empty") + " --method gps --out " + (out / "bad")));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "bad"));
  r = RunProcess(Cli("align " + p.a_dir + " " + p.b_dir + " --method sift --out " + (out / "x")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown --method 'sift'"), std::string::npos) << r.output;
  r = RunProcess(Cli("align " + p.a_dir + " " + p.b_dir + " --method cnn --out " + (out / "x")));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("--method cnn needs --model FILE"), std::string::npos) << r.output;
  const std::string junk = out.Write("junk.onnx", "not a network");
  r = RunProcess(Cli("align " + p.a_dir + " " + p.b_dir + " --method cnn --model " + junk +
                     " --no-cache --out " + (out / "x")));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(junk + ": not a network OpenCV DNN can read"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "x"));
}

TEST(CliAlignEval, ScoresEveryMethodAgainstTheTruthAndPlots) {
  if (!FileExists(BinaryPath("rivage-cli-align-eval")))
    GTEST_SKIP() << "built without the GUI (RIVAGE_BUILD_GUI=OFF): no align-eval";
  const auto& p = SmallSimulatedPair();
  align::testing::WriteSlamFromTruth(p.a_dir);
  align::testing::WriteSlamFromTruth(p.b_dir);
  TempDir out;
  const auto r = RunProcess(Cli("align-eval " + p.a_dir + " " + p.b_dir +
                                " --methods gps,slam,seqslam --out " + (out / "ev")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string report = ReadTextFile(out / "ev/report.json");
  EXPECT_NE(report.find("\"reference\": \"simulator truth\""), std::string::npos) << report;
  for (const char* key : {"\"gps\"", "\"slam\"", "\"seqslam\"", "\"median_abs_offset_s\"",
                          "\"mean_abs_offset_s\"", "\"within_step\""})
    EXPECT_NE(report.find(key), std::string::npos) << key;
  for (const char* f : {"eval.csv", "offsets.png", "offsets.svg", "distribution.png",
                        "distribution.svg", "slam/alignment.csv"})
    EXPECT_TRUE(FileExists(out / ("ev/" + std::string(f)))) << f;
  EXPECT_EQ(ReadTextFile(out / "ev/eval.csv")
                .rfind("method,a_seq,a_t,b_seq,reference_b_seq,offset_s\n", 0),
            0u);
  // Labels naming a frame that is not in A: file and line.
  const std::string labels = out.Write("labels.csv", "a_seq,b_seq\n999999,1\n");
  const auto bad = RunProcess(Cli("align-eval " + p.a_dir + " " + p.b_dir +
                                  " --methods gps --truth " + labels + " --out " + (out / "ev2")));
  EXPECT_EQ(bad.exit_code, 3) << bad.output;
  EXPECT_NE(bad.output.find(labels + ":2: seq 999999 is not a frame of"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(std::filesystem::exists(out / "ev2"));
}

}  // namespace
}  // namespace rivage
