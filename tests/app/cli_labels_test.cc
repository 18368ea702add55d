// rivage-cli label / annotate / export on a project built through core/project.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "core/labels/label_io.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/util/file.h"
#include "tests/support/label_project.h"
#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {
using testing::BinaryPath;
using testing::RunProcess;
using testing::TempDir;

// A project with a comparison of `pairs` pairs (no images: labels need none).
int64_t MakeProject(const std::string& path, int pairs) {
  project::Project p = project::Project::Create(path);
  return testing::PopulateLabelProject(&p, pairs);
}

TEST(CliLabels, StdinLinesAreAcknowledgedAfterCommitAndBadLinesNamed) {
  TempDir dir;
  const std::string path = dir / "p.rivage";
  const int64_t c = MakeProject(path, 3);
  const std::string input = dir.Write(
      "in.txt", std::to_string(c) + " 0 precise\n" + std::to_string(c) + " 1 splendid\n\n" +
                    std::to_string(c) + " 7 coarse\n" + std::to_string(c) + " 2 misaligned\n");
  const auto r = RunProcess(BinaryPath("rivage-cli") + " label " + path + " --stdin < " + input);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("committed 1\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("committed 2\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 2: quality 'splendid' is not precise, coarse or misaligned"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("line 4: comparison " + std::to_string(c) + " has no pair 7"),
            std::string::npos)
      << r.output;
  project::Project p = project::Project::Open(path);
  EXPECT_EQ(labels::LabelStore(&p).CountLabels(), 2);
}

TEST(CliLabels, SigkillDuringAStreamLosesNoAcknowledgedLabel) {
  TempDir dir;
  const std::string path = dir / "p.rivage";
  const int64_t c = MakeProject(path, 5);
  int to_child[2], from_child[2];
  ASSERT_EQ(::pipe(to_child), 0);
  ASSERT_EQ(::pipe(from_child), 0);
  const std::string cli = BinaryPath("rivage-cli");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::dup2(to_child[0], 0);
    ::dup2(from_child[1], 1);
    ::close(to_child[1]);
    ::close(from_child[0]);
    ::execl(cli.c_str(), cli.c_str(), "label", path.c_str(), "--stdin",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(to_child[0]);
  ::close(from_child[1]);
  FILE* out = ::fdopen(to_child[1], "w");
  FILE* in = ::fdopen(from_child[0], "r");
  // Many lines in flight; kill once 60 are acknowledged, while more are being written.
  for (int i = 0; i < 400; ++i)
    std::fprintf(out, "%lld %d misaligned\n", static_cast<long long>(c), i % 5);
  std::fflush(out);
  long acked = 0;
  char line[128];
  while (acked < 60 && std::fgets(line, sizeof(line), in) != nullptr) {
    if (std::sscanf(line, "committed %ld", &acked) != 1) ADD_FAILURE() << line;
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  std::fclose(out);
  std::fclose(in);
  ASSERT_EQ(acked, 60);
  project::Project p = project::Project::Open(path);
  EXPECT_EQ(p.CheckIntegrity(), "ok");
  EXPECT_GE(labels::LabelStore(&p).CountLabels(), acked);
}

TEST(CliLabels, ExportedLabelsParseBack) {
  TempDir dir;
  const std::string path = dir / "p.rivage";
  const int64_t c = MakeProject(path, 2);
  const std::string input =
      dir.Write("in.txt", std::to_string(c) + " 0 precise\n" + std::to_string(c) + " 0 coarse\n");
  ASSERT_EQ(
      RunProcess(BinaryPath("rivage-cli") + " label " + path + " --stdin < " + input).exit_code, 0);
  const auto r =
      RunProcess(BinaryPath("rivage-cli") + " export " + path + " --quiet --out " + (dir / "ex"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto labels = labels::ReadLabelsCsv(dir / "ex/labels.csv");
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[1].value, "coarse");
  EXPECT_EQ(labels::ReadLabelsJson(dir / "ex/labels.json"), labels);
  const std::string pairs = ReadTextFile(dir / "ex/pairs.csv");
  EXPECT_NE(pairs.find("," + std::string("coarse") + ","), std::string::npos) << pairs;
  const auto geo = nlohmann::json::parse(ReadTextFile(dir / "ex/changes.geojson"));
  EXPECT_EQ(geo["type"], "FeatureCollection");
  EXPECT_TRUE(FileExists(dir / "ex/report.html"));
  // A second export replaces the first whole; a folder export did not write is refused and
  // kept (exit 3) unless --force.
  dir.Write("ex/stale.txt", "old");
  ASSERT_EQ(
      RunProcess(BinaryPath("rivage-cli") + " export " + path + " --quiet --out " + (dir / "ex"))
          .exit_code,
      0);
  EXPECT_FALSE(FileExists(dir / "ex/stale.txt"));
  dir.Write("notes/keep.txt", "keep me");
  const auto refused = RunProcess(BinaryPath("rivage-cli") + " export " + path + " --quiet --out " +
                                  (dir / "notes"));
  EXPECT_EQ(refused.exit_code, 3) << refused.output;
  EXPECT_NE(refused.output.find("holds files that export did not write"), std::string::npos)
      << refused.output;
  EXPECT_EQ(ReadTextFile(dir / "notes/keep.txt"), "keep me");
  EXPECT_EQ(RunProcess(BinaryPath("rivage-cli") + " export " + path + " --quiet --force --out " +
                       (dir / "notes"))
                .exit_code,
            0);
  EXPECT_FALSE(FileExists(dir / "notes/keep.txt"));
  EXPECT_TRUE(FileExists(dir / "notes/report.html"));
  // An export that fails leaves no folder: a project that does not exist.
  const auto bad = RunProcess(BinaryPath("rivage-cli") + " export " + (dir / "none.rivage") +
                              " --quiet --out " + (dir / "ex2"));
  EXPECT_EQ(bad.exit_code, 3) << bad.output;
  EXPECT_FALSE(IsDirectory(dir / "ex2"));
}

TEST(CliLabels, AnnotateAcceptsASuggestedCandidate) {
  TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t c = 0, candidate = 0;
  {
    project::Project p = project::Project::Create(path);
    c = testing::PopulateSampleProject(&p, dir, 2);
    labels::LabelStore store(&p);
    changes::ChangeCandidate k;
    k.pair = 1;
    k.bbox = cv::Rect(40, 60, 100, 50);
    k.score = 6;
    store.StoreCandidates(c, {k});
    candidate = store.Candidates(c).at(0).id;
  }
  const std::string cli = BinaryPath("rivage-cli") + " annotate " + path + " --comparison " +
                          std::to_string(c) + " --category erosion --severity 2 --candidate ";
  const auto r = RunProcess(cli + std::to_string(candidate));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  {
    project::Project p = project::Project::Open(path, project::OpenMode::kReadOnly);
    labels::LabelStore store(&p);
    const auto annotations = store.Annotations(c);
    ASSERT_EQ(annotations.size(), 1u);
    EXPECT_EQ(r.output, std::to_string(annotations[0].id) + "\n");
    EXPECT_EQ(annotations[0].candidate, candidate);
    EXPECT_EQ(annotations[0].pair, 1);
    EXPECT_EQ(annotations[0].category, "erosion");
    EXPECT_EQ(annotations[0].BoundingBox(), cv::Rect2d(40, 60, 100, 50));
    EXPECT_EQ(store.Candidates(c).at(0).status, "accepted");
  }
  // Not with a polygon of its own (usage); an unknown candidate is a failure naming it.
  EXPECT_EQ(RunProcess(cli + std::to_string(candidate) + " --polygon \"1,1 5,1 5,5\"").exit_code,
            2);
  const auto unknown = RunProcess(cli + std::to_string(candidate + 9));
  EXPECT_EQ(unknown.exit_code, 3) << unknown.output;
  EXPECT_NE(unknown.output.find("no change candidate " + std::to_string(candidate + 9)),
            std::string::npos)
      << unknown.output;
}

}  // namespace
}  // namespace rivage
