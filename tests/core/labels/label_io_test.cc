#include "core/labels/label_io.h"

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {
using testing::TempDir;

std::vector<labels::Label> SampleHistory() {
  std::vector<labels::Label> h;
  labels::Label q;
  q.id = 1;
  q.kind = labels::LabelKind::kQuality;
  q.comparison = 3;
  q.pair = 7;
  q.a_survey = "140616";
  q.b_survey = "140707";
  q.a_seq = 120;
  q.b_seq = 131;
  q.value = "precise";
  q.seconds = 2.3456789012345;
  q.author = "Anne \"the labeller\", Metz";  // quotes and a comma
  q.created_at = "2026-12-15T08:07:36.120Z";
  h.push_back(q);
  labels::Label c = q;
  c.id = 2;
  c.kind = labels::LabelKind::kCorrespondence;
  c.value = "matched";
  c.points = {{10.5, 20.25, 300, 30}, {0, 0, 352, 240}};
  c.a_width = c.b_width = 352;
  c.a_height = c.b_height = 240;
  c.seconds = 200;
  c.author = "line1\nline2";
  h.push_back(c);
  labels::Label t;
  t.id = 3;
  t.kind = labels::LabelKind::kCoarseTruth;
  t.a_survey = "140616";
  t.b_survey = "140707";
  t.a_seq = 120;
  t.b_seq = 133;
  t.start_b_seq = 128;
  t.value = "confirmed";
  t.seconds = 12;
  h.push_back(t);
  labels::Label u = q;
  u.id = 4;
  u.value = "coarse";  // replaces label 1
  h.push_back(u);
  return h;
}

TEST(LabelIo, CsvAndJsonRoundTripEveryField) {
  TempDir dir;
  const auto history = SampleHistory();
  labels::WriteLabelsCsv(dir / "labels.csv", history);
  labels::WriteLabelsJson(dir / "labels.json", history);
  EXPECT_EQ(labels::ReadLabelsCsv(dir / "labels.csv"), history);
  EXPECT_EQ(labels::ReadLabelsJson(dir / "labels.json"), history);
  // The latest flag: label 1 was replaced by label 4.
  const auto rows = labels::ParseCsv(ReadTextFile(dir / "labels.csv"), "labels.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1].fields.back(), "0");
  EXPECT_EQ(rows[4].fields.back(), "1");
  EXPECT_EQ(rows[2].fields[17], "10.5 20.25 300 30;0 0 352 240");
}

TEST(LabelIo, CsvErrorsNameFileAndLine) {
  const std::string header = labels::LabelsToCsv({});
  std::string text = labels::LabelsToCsv(SampleHistory());
  // Row of label 3 (line 5: label 2's author spans two lines) with a bad a_seq.
  const size_t at = text.find("3,coarse_truth,0,-1,140616,120");
  ASSERT_NE(at, std::string::npos);
  text.replace(text.find("120", at), 3, "x12");
  try {
    labels::LabelsFromCsv(text, "labels.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "labels.csv:5: a_seq 'x12' is not an integer");
  }
  EXPECT_THROW(labels::LabelsFromCsv("a,b\n", "x.csv"), Error);
  EXPECT_THROW(labels::LabelsFromCsv(header + "1,quality\n", "x.csv"), Error);
  EXPECT_THROW(labels::LabelsFromCsv(header + "\"open", "x.csv"), Error);
}

TEST(LabelIo, JsonOfANewerVersionIsAClearError) {
  try {
    labels::LabelsFromJson(R"({"format": "rivage-labels", "version": 2, "labels": []})", "l.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "l.json: version 2 is not 1 (written by a newer Rivage?)");
  }
  EXPECT_THROW(labels::LabelsFromJson("{", "l.json"), Error);
  EXPECT_THROW(labels::LabelsFromJson(
                   R"({"format": "rivage-labels", "version": 1, "labels": [{}]})", "l.json"),
               Error);
}

TEST(LabelIo, CsvNumbersAreShortestExact) {
  EXPECT_EQ(labels::CsvNumber(0.1), "0.1");
  EXPECT_EQ(labels::CsvNumber(180), "180");
  EXPECT_EQ(labels::CsvNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(labels::CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(labels::CsvField("plain"), "plain");
}

}  // namespace
}  // namespace rivage
