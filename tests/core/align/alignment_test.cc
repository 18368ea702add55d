#include "core/align/alignment.h"

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "tests/support/temp_dir.h"

namespace rivage::align {
namespace {
using testing::TempDir;

TEST(AlignmentCsv, RoundTripsMatchesInOrder) {
  TempDir dir;
  Alignment a;
  a.matches = {{10, 12, -41.0}, {13, 15, 0.25}, {16, 15, 1e-7}};
  const std::string path = JoinPath(dir.path(), "alignment.csv");
  WriteAlignmentCsv(path, a);
  EXPECT_TRUE(StartsWith(ReadTextFile(path), "a_seq,b_seq,score\n"));
  const Alignment b = ReadAlignmentCsv(path);
  ASSERT_EQ(b.matches.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(b.matches[i].a_seq, a.matches[i].a_seq);
    EXPECT_EQ(b.matches[i].b_seq, a.matches[i].b_seq);
    EXPECT_DOUBLE_EQ(b.matches[i].score, a.matches[i].score);
  }
}

TEST(AlignmentCsv, ReadsALabelsFileWithoutScores) {
  TempDir dir;
  const std::string path = JoinPath(dir.path(), "labels.csv");
  WriteTextFile(path, "a_seq,b_seq\n1,2\n3,5\n");
  const Alignment b = ReadAlignmentCsv(path);
  ASSERT_EQ(b.matches.size(), 2u);
  EXPECT_EQ(b.matches[1].b_seq, 5);
  EXPECT_EQ(b.matches[1].score, 0.0);
}

TEST(AlignmentCsv, NamesFileAndLineOfABadRow) {
  TempDir dir;
  const std::string path = JoinPath(dir.path(), "alignment.csv");
  WriteTextFile(path, "a_seq,b_seq,score\n1,2,0\nx,3,0\n");
  try {
    ReadAlignmentCsv(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3:"), std::string::npos) << e.what();
  }
}

TEST(AlignmentCsv, EmptyFileIsAnError) {
  TempDir dir;
  const std::string path = JoinPath(dir.path(), "alignment.csv");
  WriteTextFile(path, "a_seq,b_seq,score\n");
  EXPECT_THROW(ReadAlignmentCsv(path), Error);
}

}  // namespace
}  // namespace rivage::align
