#include "core/util/atomic_output.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::vector<std::string> Names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(WriteFileAtomically, ReplacesWholeAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir / "a.txt";
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second, longer");
  EXPECT_EQ(ReadTextFile(path), "second, longer");
  EXPECT_EQ(Names(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(WriteFileAtomically, FailureNamesTheFileAndKeepsTheOld) {
  TempDir dir;
  const std::string path = dir / "a.txt";
  WriteFileAtomically(path, "old");
  ::chmod(dir.path().c_str(), 0555);  // read-only folder: no temporary can be made
  if (::geteuid() != 0) {
    try {
      WriteFileAtomically(path, "new");
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write: Permission denied", 0), 0u)
          << e.what();
    }
    EXPECT_EQ(ReadTextFile(path), "old");
  }
  ::chmod(dir.path().c_str(), 0755);
  EXPECT_THROW(WriteFileAtomically(dir / "missing/a.txt", "x"), Error);
}

TEST(AtomicFile, InvisibleUntilCommitKeepsTheExtension) {
  TempDir dir;
  const std::string path = dir / "flow.flo";
  {
    AtomicFile file(path);
    EXPECT_TRUE(EndsWith(file.temp_path(), "flow.flo"));
    std::ofstream(file.temp_path()) << "abc";
    EXPECT_FALSE(FileExists(path));
    file.Commit();
  }
  EXPECT_EQ(ReadTextFile(path), "abc");
  {
    AtomicFile file(path);
    std::ofstream(file.temp_path()) << "half";
  }  // not committed: the old file stays, the temporary goes
  EXPECT_EQ(ReadTextFile(path), "abc");
  EXPECT_EQ(Names(dir.path()), std::vector<std::string>{"flow.flo"});
  AtomicFile unwritten(dir / "x.png");
  EXPECT_THROW(unwritten.Commit(), Error);
}

TEST(OutputFolder, AppearsOnlyOnCommitWithItsMarker) {
  TempDir dir;
  const std::string out = dir / "new/deeper/out";
  {
    OutputFolder folder(out, "register");
    WriteFileAtomically(folder.File("a.txt"), "1");
    EXPECT_FALSE(fs::exists(out));
    folder.Commit();
  }
  EXPECT_EQ(ReadTextFile(out + "/a.txt"), "1");
  EXPECT_EQ(OutputFolderCreator(out), "register");
  EXPECT_EQ(Names(dir / "new/deeper"), std::vector<std::string>{"out"});
}

TEST(OutputFolder, FailureRemovesStagingAndTheParentsItCreated) {
  TempDir dir;
  {
    OutputFolder folder(dir / "a/b/out", "simulate");
    WriteFileAtomically(folder.File("x"), "partial");
  }  // destroyed without Commit, as when an exception goes through
  EXPECT_TRUE(Names(dir.path()).empty());
}

TEST(OutputFolder, ReplacesItsOwnOutputWholeButRefusesForeignFiles) {
  TempDir dir;
  const std::string out = dir / "out";
  {
    OutputFolder folder(out, "register");
    WriteFileAtomically(folder.File("old-only.txt"), "old");
    folder.Commit();
  }
  {
    OutputFolder folder(out, "register");
    WriteFileAtomically(folder.File("a.txt"), "new");
    folder.Commit();
  }
  // Nothing of the first run is left: the folder is one run's.
  EXPECT_EQ(Names(out), (std::vector<std::string>{".rivage-complete", "a.txt"}));
  EXPECT_EQ(Names(dir.path()), std::vector<std::string>{"out"});

  const std::string survey = dir.Write("survey/image_auxilliary.csv", "data");
  try {
    OutputFolder folder(dir / "survey", "simulate");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir / "survey" +
                  ": holds files that simulate did not write; not replacing them (--force "
                  "replaces the whole folder)");
  }
  EXPECT_THROW(OutputFolder(dir / "out", "simulate"), Error);  // another command's output
  EXPECT_EQ(ReadTextFile(survey), "data");
  {
    OutputFolder folder(dir / "survey", "simulate", /*replace=*/true);
    folder.Commit();
  }
  EXPECT_FALSE(FileExists(survey));
}

TEST(OutputFolder, RefusesAFileAndRemovesStagingOfDeadProcesses) {
  TempDir dir;
  dir.Write("file", "x");
  EXPECT_THROW(OutputFolder(dir / "file", "register"), Error);
  EXPECT_THROW(OutputFolder(dir / "file/out", "register"), Error);
  // A staging folder of a process that no longer exists, as kill -9 leaves it.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string stale = dir / (".out.partial-" + std::to_string(child) + "-0");
  fs::create_directories(stale);
  OutputFolder folder(dir / "out", "register");
  EXPECT_FALSE(fs::exists(stale));
}

}  // namespace
}  // namespace rivage
