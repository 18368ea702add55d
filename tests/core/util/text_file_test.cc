#include "core/util/text_file.h"

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::TempDir;

std::string ErrorOf(const std::string& path, size_t line_max, size_t file_max) {
  try {
    ReadTextTable(path, line_max, file_max);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReadTextTable, ReadsWholeDropsTheBomAndBoundsLinesAndSize) {
  TempDir dir;
  const std::string ok = dir.Write("ok.csv",
                                   "\xEF\xBB\xBF"
                                   "a,b\n1,2\n3,4");
  EXPECT_EQ(ReadTextTable(ok), "a,b\n1,2\n3,4");
  EXPECT_EQ(ReadTextTable(ok, 4, 100), "a,b\n1,2\n3,4") << "the BOM does not count";
  const std::string long_line = dir.Write("long.csv", "a,b\n1,2\n" + std::string(200000, 'x'));
  EXPECT_EQ(ErrorOf(long_line, 1000, 1 << 30),
            long_line + ":3: line longer than 1000 bytes: not a text table");
  EXPECT_EQ(ErrorOf(ok, 100, 5), ok + ": 14 bytes, more than the 5 a table may have");
  EXPECT_EQ(ErrorOf(dir / "none.csv", 100, 100),
            dir / "none.csv" + ": cannot open: No such file or directory");
  EXPECT_EQ(ErrorOf(dir.path(), 100, 100), dir.path() + ": not a regular file");
  EXPECT_EQ(StripUtf8Bom("\xEF\xBB\xBFx"), "x");
  EXPECT_EQ(StripUtf8Bom("\xEF\xBBx"), "\xEF\xBBx");
}

}  // namespace
}  // namespace rivage
