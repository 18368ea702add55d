// rivage-cli viewset, run as a user would: outputs, exit codes, all-or-nothing writing.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "core/util/file.h"
#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::TempDir;

// Empty when the file cannot be read (the expectations on its contents then fail).
std::string Read(const std::string& path) { return FileExists(path) ? ReadTextFile(path) : ""; }

// A generic-format survey: the boat heads east along y = 0 (camera to starboard, south),
// one frame every 0.5 m, seqs from first_seq; the images exist (empty files: viewset never
// decodes them).
void WriteSurvey(const TempDir& dir, const std::string& id, int frames, double x0, long first_seq) {
  std::string csv = "t,seq,image,x,y,yaw,pan,tilt,omega\n";
  for (int i = 0; i < frames; ++i) {
    const std::string image = "img/" + std::to_string(first_seq + i) + ".jpg";
    dir.Write(id + "/" + image, "");
    csv += std::to_string(i) + "," + std::to_string(first_seq + i) + "," + image + "," +
           std::to_string(x0 + 0.5 * i) + ",0,0,1.5707963,0.2," + (i == 7 ? "0.3" : "0") + "\n";
  }
  dir.Write(id + "/survey.csv", csv);
}

class CliViewSet : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteSurvey(dir_, "140616", 101, 0.0, 100);
    WriteSurvey(dir_, "140707", 101, 0.25, 5100);
    std::string al = "a_seq,b_seq,score\n";
    for (int i = 0; i < 101; ++i)
      al += std::to_string(100 + i) + "," + std::to_string(5100 + i) + ",0\n";
    dir_.Write("al/alignment.csv", al);
  }
  std::string Run(const std::string& args, int* code) const {
    const auto r = testing::RunProcess(testing::BinaryPath("rivage-cli") + " viewset " +
                                       dir_ / "140616" + " " + dir_ / "140707" + " " + args);
    *code = r.exit_code;
    return r.output;
  }
  TempDir dir_;
};

TEST_F(CliViewSet, WritesTheViewSetAndTheReport) {
  int code = 0;
  const std::string out = Run("--alignment " + dir_ / "al" + " --out " + dir_ / "vs", &code);
  ASSERT_EQ(code, 0) << out;
  const std::string csv = Read(dir_ / "vs/viewset.csv");
  ASSERT_EQ(csv.rfind("a_seq,b_seq\n", 0), 0u) << csv;
  int rows = 0;
  long last_a = -1;
  std::istringstream lines(csv.substr(12));
  for (std::string line; std::getline(lines, line); ++rows) {
    const long a = std::stol(line.substr(0, line.find(',')));
    const long b = std::stol(line.substr(line.find(',') + 1));
    EXPECT_EQ(b, a + 5000) << line;
    EXPECT_GT(a, last_a);  // A's order
    EXPECT_NE(a, 107);     // frame 7 of A turns at 0.3 rad/s: blurred
    last_a = a;
  }
  // 50 m of shore, ~11 m per view: a handful of views.
  EXPECT_GE(rows, 5);
  EXPECT_LE(rows, 12);
  const std::string report = Read(dir_ / "vs/report.json");
  EXPECT_NE(report.find("\"candidates\": 101,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"selected\": " + std::to_string(rows) + ","), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(report)["coverage"].get<double>(), 1.0) << report;
  EXPECT_NE(report.find("\"time_s\": "), std::string::npos);
  EXPECT_NE(report.find("\"motion_blur\": 1,"), std::string::npos);
  EXPECT_NE(report.find("\"a\": \"poses\""), std::string::npos);  // no slam/ folder
  EXPECT_TRUE(std::filesystem::exists(dir_ / "vs/shore.csv"));
  // Only the output folder beside the inputs: no staging folder left.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_.path()))
    entries += !e.is_regular_file();
  EXPECT_EQ(entries, 4);  // 140616, 140707, al, vs

  // --json prints the same report; a second run replaces the folder as a whole.
  dir_.Write("vs/stale.txt", "old");
  const std::string json = Run(
      "--alignment " + dir_ / "al/alignment.csv" + " --out " + dir_ / "vs" + " --json 2>/dev/null",
      &code);
  EXPECT_EQ(code, 0);
  EXPECT_NE(json.find("\"selected\": " + std::to_string(rows) + ","), std::string::npos) << json;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "vs/stale.txt"));
}

// viewset writes through OutputFolder: a folder it did not write (here a survey) is refused
// and left as it was, exit 3; --force replaces it.
TEST_F(CliViewSet, RefusesAFolderItDidNotWriteUnlessForced) {
  dir_.Write("mine/notes.txt", "keep me");
  int code = 0;
  std::string out = Run("--alignment " + dir_ / "al" + " --out " + dir_ / "mine", &code);
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find(dir_ / "mine" + ": holds files that viewset did not write"), std::string::npos)
      << out;
  EXPECT_EQ(Read(dir_ / "mine/notes.txt"), "keep me");
  out = Run("--alignment " + dir_ / "al" + " --out " + dir_ / "mine" + " --force", &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_FALSE(FileExists(dir_ / "mine/notes.txt"));
  EXPECT_EQ(Read(dir_ / "mine/.rivage-complete"), "viewset\n");
  // Another command's complete output is not viewset's either.
  dir_.Write("reg/.rivage-complete", "register\n");
  Run("--alignment " + dir_ / "al" + " --out " + dir_ / "reg", &code);
  EXPECT_EQ(code, 3);
  EXPECT_EQ(Read(dir_ / "reg/.rivage-complete"), "register\n");
}

TEST_F(CliViewSet, UnknownFramesExitOne) {
  dir_.Write("al/alignment.csv", "a_seq,b_seq\n100,5100\n150,5150\n999,5101\n");
  int code = 0;
  const std::string out = Run("--alignment " + dir_ / "al" + " --out " + dir_ / "vs", &code);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("1 pairs of " + dir_ / "al/alignment.csv" + " name frames not in the surveys"),
            std::string::npos)
      << out;
  EXPECT_NE(Read(dir_ / "vs/report.json").find("\"unknown_frame\": 1,"), std::string::npos);
}

TEST_F(CliViewSet, FailuresLeaveNothingUnderTheOutputFolder) {
  int code = 0;
  dir_.Write("bad/alignment.csv", "a_seq,b_seq\n100,x\n");
  std::string out = Run("--alignment " + dir_ / "bad" + " --out " + dir_ / "vs", &code);
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find(dir_ / "bad/alignment.csv" + ":2: a_seq and b_seq must be integers"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "vs"));
  // A bad option value is a usage error (exit 2), as for every command.
  out = Run("--alignment " + dir_ / "al" + " --out " + dir_ / "vs" + " --cell 0", &code);
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("view set: cell_size_m must be > 0"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "vs"));
  // An alignment of other surveys.
  dir_.Write("other/alignment.csv", "a_seq,b_seq\n1,2\n");
  out = Run("--alignment " + dir_ / "other" + " --out " + dir_ / "vs", &code);
  EXPECT_EQ(code, 3) << out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "vs"));
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_.path()))
    entries += !e.is_regular_file();
  EXPECT_EQ(entries, 5);  // 140616, 140707, al, bad, other: no staging folder left
  out = Run("--alignment " + dir_ / "al", &code);
  EXPECT_EQ(code, 2) << out;
}

}  // namespace
}  // namespace rivage
