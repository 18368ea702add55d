// rivage-cli against bad options, interruptions and existing data (docs/robustness.md).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "tests/support/run_process.h"
#include "tests/support/spawn.h"
#include "tests/support/temp_dir.h"
#include "tests/support/time_budget.h"

namespace rivage {
namespace {

namespace fs = std::filesystem;
using testing::BinaryPath;
using testing::RunProcess;
using testing::TempDir;

std::string Cli() { return BinaryPath("rivage-cli"); }
std::string Sample() { return testing::SymphonySample(); }

size_t CountFiles(const std::string& dir) {
  size_t n = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec))
    n += it->is_regular_file();
  return n;
}

// Waits (up to 20 s) until a staging folder of an OutputFolder appears below `dir`: the
// command is then past its start-up, with its signal handlers installed, and writing.
bool WaitForStaging(const std::string& dir) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
         it.increment(ec))
      if (it->path().filename().string().find(".partial-") != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST(CliOptions, BadNumbersAreUsageErrorsNamingTheOption) {
  TempDir dir;
  const std::string sim = Cli() + " simulate --out " + (dir / "s") + " --dates 2014-01-06 ";
  struct Case {
    std::string args, message;
  } cases[] = {
      // 1e-18 once died of SIGFPE in lround(10 / fps); 0 once meant the preset's default.
      {"--fps 1e-18", "option --fps: 1e-18 is out of range [0.001, 10]"},
      {"--fps 0", "option --fps: 0 is out of range [0.001, 10]"},
      {"--fps 7", "option --fps: 10 / 7 is not a whole number"},
      {"--fps x", "option --fps: 'x' is not a number"},
      // 2^32 + 2 once simulated seed 2.
      {"--seed 4294967298", "option --seed: 4294967298 is out of range [0, 4294967295]"},
      {"--seed -1", "option --seed: -1 is out of range"},
      {"--threads 0", "option --threads: 0 is out of range [1, 256]"},
      {"--size big", "option --size: must be full or half"},
      {"--preset huge", "option --preset: must be tiny or demo"},
      {"--dates 2014-13-01", "option --dates: '2014-13-01' is not a date"},
  };
  for (const Case& c : cases) {
    const auto r = RunProcess(sim + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
    EXPECT_EQ(r.output.find("SimulateOptions"), std::string::npos) << "internal name shown";
  }
  EXPECT_FALSE(fs::exists(dir / "s")) << "a refused command creates nothing";
  const std::string a = Sample() + "/0005/0783.jpg", b = Sample() + "/0005/0784.jpg";
  for (const std::string args :
       {"--size 0x0", "--levels 9", "--threads -1", "--tolerance inf", "--patience 4294967297"}) {
    const auto r =
        RunProcess(Cli() + " register " + a + " " + b + " --out " + (dir / "r") + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
  }
  const auto r =
      RunProcess(Cli() + " slam " + Sample() + " --out " + (dir / "m") + " --step 4294967297");
  EXPECT_EQ(r.exit_code, 2) << r.output;  // once silently 1
  EXPECT_FALSE(fs::exists(dir / "r"));
  EXPECT_FALSE(fs::exists(dir / "m"));
}

TEST(CliOutputs, SimulateRefusesToReplaceARealSurvey) {
  TempDir dir;
  fs::copy(Sample(), dir / "140106", fs::copy_options::recursive);
  const std::string csv = dir / "140106/image_auxilliary.csv", before = testing::ReadBytes(csv);
  const auto r = RunProcess(Cli() + " simulate --out " + dir.path() +
                            " --fps 0.1 --dates 2014-01-06 --seed 3");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("140106: holds files that simulate did not write"), std::string::npos)
      << r.output;
  EXPECT_EQ(testing::ReadBytes(csv), before);
  EXPECT_EQ(CountFiles(dir.path()), CountFiles(Sample()));
}

TEST(CliOutputs, SimulateReplacesItsOwnSurveyWholeWithMarker) {
  TempDir dir;
  const std::string sim =
      Cli() + " simulate --out " + dir.path() + " --dates 2014-06-16 --fps 0.02 --seed 4";
  ASSERT_EQ(RunProcess(sim + " --size full").exit_code, 0);
  const size_t full = CountFiles(dir.path());
  ASSERT_EQ(RunProcess(sim + " --size half").exit_code, 0);
  EXPECT_EQ(testing::ReadBytes(dir / "140616/.rivage-complete"), "simulate\n");
  // One run's images only: no survey mixing two sizes, no staging folder left.
  EXPECT_EQ(CountFiles(dir.path()), full);
  EXPECT_NE(testing::ReadBytes(dir / "140616/truth/scene.txt").find("image_scale 0.5"),
            std::string::npos);
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += !e.path().empty();
  EXPECT_EQ(entries, 1u);
}

TEST(CliInterrupt, SigintCancelsSimulateWithinASecondAndRemovesItsOutput) {
  TempDir dir;
  const pid_t pid = testing::Spawn({Cli(), "simulate", "--out", dir / "int", "--preset", "tiny"});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(WaitForStaging(dir.path()));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // some frames written
  ::kill(pid, SIGINT);
  double waited = 0;
  EXPECT_EQ(testing::WaitExit(pid, std::chrono::seconds(10), &waited), 4);
  EXPECT_LT(waited, testing::TimeBudgetSeconds(1.0));
  EXPECT_EQ(CountFiles(dir.path()), 0u);
  EXPECT_FALSE(fs::exists(dir / "int"));
}

TEST(CliInterrupt, SigtermCancelsRegisterAndKeepsTheEarlierResult) {
  TempDir dir;
  const std::string a = Sample() + "/0005/0783.jpg", b = Sample() + "/0005/0784.jpg";
  const std::string out = dir / "reg";
  ASSERT_EQ(RunProcess(Cli() + " register " + a + " " + b + " --size 64x48 --out " + out).exit_code,
            0);
  const std::string flow = testing::ReadBytes(out + "/flow.flo");
  // Upscaled and without the early stop, so that the flow takes seconds even on a quiet machine
  // and the signal lands while it runs, not after a (now fast) run has finished: once the
  // progress says the descriptors are made (building them has no cancel point; under a
  // sanitizer on a loaded machine that alone took 50 s), the two flows are running.
  const std::string log = dir / "register.log";
  const pid_t pid = testing::Spawn(
      {Cli(), "register", a, b, "--size", "1056x720", "--patience", "0", "--out", out}, log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(WaitForStaging(dir.path()));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (testing::ReadBytes(log).find("dense SIFT") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(testing::WaitExit(pid, std::chrono::seconds(60)), 4);
  EXPECT_TRUE(testing::ReadBytes(out + "/flow.flo") == flow) << "the earlier flow.flo is kept";
  fs::remove(log);
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += !e.path().empty();
  EXPECT_EQ(entries, 1u) << "the staging folder is removed";
}

TEST(CliOutputs, RegisterRefusesAForeignFolderAndFailuresLeaveNothing) {
  TempDir dir;
  const std::string a = Sample() + "/0005/0783.jpg", b = Sample() + "/0005/0784.jpg";
  dir.Write("mine/notes.txt", "keep me");
  auto r = RunProcess(Cli() + " register " + a + " " + b + " --size 64x48 --out " + (dir / "mine"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_EQ(testing::ReadBytes(dir / "mine/notes.txt"), "keep me");
  r = RunProcess(Cli() + " register " + a + " " + b + " --size 64x48 --force --out " +
                 (dir / "mine"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "mine/notes.txt"));
  // A failure (unreadable B) leaves no folder behind.
  r = RunProcess(Cli() + " register " + a + " " + (dir / "none.jpg") + " --out " + (dir / "new/x"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_FALSE(fs::exists(dir / "new"));
}

std::string CopySample(const TempDir& dir) {
  fs::copy(Sample(), dir / "140106", fs::copy_options::recursive);
  return dir / "140106";
}

TEST(CliInputs, DuplicateSeqAndBomAreReportedByInfo) {
  TempDir dir;
  const std::string survey = CopySample(dir);
  std::string csv = testing::ReadBytes(survey + "/image_auxilliary.csv");
  const size_t at = csv.find(",5786.000000,");
  ASSERT_NE(at, std::string::npos);
  csv.replace(at, 13, ",5785.000000,");
  std::ofstream(survey + "/image_auxilliary.csv", std::ios::binary) << "\xEF\xBB\xBF" << csv;
  const auto r = RunProcess(Cli() + " info " + survey + " --json 2>/dev/null");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // a rejected row
  EXPECT_NE(r.output.find("\"rows\": 421,"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("duplicate seq 5785 (also on line"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"duplicate_seq\": 1"), std::string::npos) << r.output;
}

TEST(CliInputs, VerifyImagesSummaryAndWarningAgree) {
  TempDir dir;
  const std::string survey = CopySample(dir);
  const std::string image = survey + "/0005/0784.jpg";
  const std::string jpeg = testing::ReadBytes(image);
  std::ofstream(image, std::ios::binary) << jpeg.substr(0, 20000);
  const auto r = RunProcess(Cli() + " info " + survey + " --json --verify-images 2>/dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // 414 files are missing and one is truncated: 415 everywhere (once 415 vs 414).
  EXPECT_NE(r.output.find("\"images_missing\": 415,"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("415 of 421 images are missing or unreadable"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("414 of 421"), std::string::npos) << r.output;
}

TEST(CliInputs, TruncatedJpegIsRefusedByRegister) {
  TempDir dir;
  const std::string jpeg = testing::ReadBytes(Sample() + "/0005/0784.jpg");
  std::ofstream(dir / "trunc.jpg", std::ios::binary) << jpeg.substr(0, 20000);
  const auto r = RunProcess(Cli() + " register " + Sample() + "/0005/0783.jpg " +
                            (dir / "trunc.jpg") + " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("trunc.jpg: cannot read image (Premature end of JPEG file)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliInputs, HugeSingleLineCsvFailsFastNamingTheLine) {
  TempDir dir;
  fs::create_directories(dir / "140106");
  {
    std::ofstream out(dir / "140106/image_auxilliary.csv", std::ios::binary);
    const std::string block(1 << 20, 'x');
    for (int i = 0; i < 64; ++i) out << block;  // 64 MB, one line
  }
  const auto start = std::chrono::steady_clock::now();
  const auto r = RunProcess(Cli() + " info " + (dir / "140106"));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            testing::TimeBudgetSeconds(5.0));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("image_auxilliary.csv:1: line longer than 65536 bytes"),
            std::string::npos)
      << r.output;
}

TEST(CliInputs, NotAFolderIsNamedForWhatItIs) {
  TempDir dir;
  dir.Write("file.txt", "x");
  const auto r = RunProcess(Cli() + " info " + (dir / "file.txt"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("file.txt: a file, not a folder (a survey is a folder)"),
            std::string::npos)
      << r.output;
}

TEST(Gui, HelpAndVersionNeedNoDisplayAndNoDisplayIsSaid) {
  const std::string app = BinaryPath("rivage");
  if (!fs::exists(app)) GTEST_SKIP() << "built without the GUI";
  const std::string no_display = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM ";
  auto r = RunProcess(no_display + app + " --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;  // once an abort inside Qt
  EXPECT_NE(r.output.find("Usage:"), std::string::npos) << r.output;
  r = RunProcess(no_display + app + " --version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Rivage 0."), std::string::npos) << r.output;
  r = RunProcess(no_display + app + " " + Sample());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("rivage: no display"), std::string::npos) << r.output;
}

TEST(Cli, VersionIsPrinted) {
  const auto r = RunProcess(Cli() + " --version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output.rfind("rivage-cli 0.", 0), 0u) << r.output;
}

}  // namespace
}  // namespace rivage
