#include "core/util/staged_dir.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

namespace fs = std::filesystem;

int Entries(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += (void(e), 1);
  return n;
}

TEST(StagedDirectory, AppearsWholeOnCommitOnly) {
  testing::TempDir tmp;
  const std::string out = tmp / "sub/out";
  {
    StagedDirectory staged(out);
    WriteTextFile(staged.File("a.txt"), "1");
    EXPECT_FALSE(fs::exists(out));  // nothing under the final name while writing
    staged.Commit();
  }
  EXPECT_EQ(ReadTextFile(out + "/a.txt"), "1");
  EXPECT_EQ(Entries(tmp / "sub"), 1);
  EXPECT_EQ(fs::status(out).permissions() & fs::perms::others_read, fs::perms::others_read);
}

TEST(StagedDirectory, ReplacesAnEarlierFolderAndCleansUpWithoutCommit) {
  testing::TempDir tmp;
  const std::string out = tmp / "out";
  tmp.Write("out/old.txt", "old");
  {
    StagedDirectory staged(out);
    WriteTextFile(staged.File("new.txt"), "new");
    // Destroyed without Commit (an error): the earlier folder stays as it was.
  }
  EXPECT_TRUE(fs::exists(out + "/old.txt"));
  EXPECT_EQ(Entries(tmp.path()), 1);
  {
    StagedDirectory staged(out);
    WriteTextFile(staged.File("new.txt"), "new");
    staged.Commit();
  }
  EXPECT_FALSE(fs::exists(out + "/old.txt"));
  EXPECT_EQ(ReadTextFile(out + "/new.txt"), "new");
  EXPECT_EQ(Entries(tmp.path()), 1);
}

TEST(StagedDirectory, RefusesAFile) {
  testing::TempDir tmp;
  const std::string file = tmp.Write("f", "x");
  try {
    StagedDirectory staged(file);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), file + ": exists and is not a folder");
  }
}

}  // namespace
}  // namespace rivage
