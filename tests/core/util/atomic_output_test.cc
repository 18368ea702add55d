#include "core/util/atomic_output.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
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

// Runs `fn` in a child process (to change limits or the user there) and returns what it
// printed on the pipe: the child reports the error message it saw.
template <typename Fn>
std::string InChild(Fn&& fn) {
  int fds[2];
  if (::pipe(fds) != 0) return "no pipe";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const std::string message = fn();
    [[maybe_unused]] const ssize_t n = ::write(fds[1], message.data(), message.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string out;
  char buffer[512];
  ssize_t n;
  while ((n = ::read(fds[0], buffer, sizeof(buffer))) > 0) out.append(buffer, n);
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
  return out;
}

std::string ErrorOfWrite(const std::string& path, const std::string& contents) {
  try {
    WriteFileAtomically(path, contents);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(WriteFileAtomically, DiskFullKeepsTheOldFileAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir / "a.txt";
  WriteFileAtomically(path, "old");
  // A file size limit fails the write as a full disk does (EFBIG instead of ENOSPC).
  const std::string error = InChild([&] {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{1000, 1000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    return ErrorOfWrite(path, std::string(100000, 'x'));
  });
  EXPECT_EQ(error, path + ": write error: File too large");
  EXPECT_EQ(ReadTextFile(path), "old");
  EXPECT_EQ(Names(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(WriteFileAtomically, ReadOnlyFolderNamesTheFileAndKeepsTheOld) {
  TempDir dir;
  const std::string path = dir / "a.txt";
  WriteFileAtomically(path, "old");
  ::chmod(dir.path().c_str(), 0555);
  const std::string error = InChild([&] {
    if (::geteuid() == 0 && ::setuid(65534) != 0) return std::string("cannot drop root");
    return ErrorOfWrite(path, "new");
  });
  ::chmod(dir.path().c_str(), 0755);
  EXPECT_EQ(error, path + ": cannot write: Permission denied");
  EXPECT_EQ(ReadTextFile(path), "old");
  EXPECT_EQ(ErrorOfWrite(dir / "missing/a.txt", "x"),
            dir / "missing/a.txt" + ": cannot write: No such file or directory");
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

TEST(OutputFolder, WriteFileWritesIntoStagingAndShowsOnlyAfterCommit) {
  TempDir dir;
  const std::string out = dir / "out";
  {
    OutputFolder folder(out, "register");
    folder.WriteFile("report.json", "{}\n");
    folder.WriteFile("report.json", "{\"a\": 1}\n");  // rewritten whole, not appended
    EXPECT_EQ(ReadTextFile(folder.File("report.json")), "{\"a\": 1}\n");
    EXPECT_FALSE(fs::exists(out));
    // No temporary beside it: the staging folder holds the file alone until the marker.
    EXPECT_EQ(Names(folder.staging()), std::vector<std::string>{"report.json"});
    // A name it cannot create is refused, naming the file.
    fs::create_directory(folder.File("taken"));
    try {
      folder.WriteFile("taken", "x");
      ADD_FAILURE() << "writing over a folder did not throw";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(folder.File("taken") + ": cannot write"),
                std::string::npos)
          << e.what();
    }
    fs::remove(folder.File("taken"));
    folder.Commit();
  }
  EXPECT_EQ(ReadTextFile(out + "/report.json"), "{\"a\": 1}\n");
  EXPECT_EQ(Names(out), (std::vector<std::string>{".rivage-complete", "report.json"}));
  EXPECT_EQ(OutputFolderCreator(out), "register");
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
