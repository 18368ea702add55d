#include "core/labels/label.h"

#include <gtest/gtest.h>

#include "core/util/error.h"

namespace rivage {
namespace {

labels::Label Quality(int64_t id, int64_t comparison, int pair, const std::string& value) {
  labels::Label l;
  l.id = id;
  l.kind = labels::LabelKind::kQuality;
  l.comparison = comparison;
  l.pair = pair;
  l.value = value;
  return l;
}

TEST(Label, QualityNamesRoundTrip) {
  for (labels::AlignmentQuality q :
       {labels::AlignmentQuality::kPrecise, labels::AlignmentQuality::kCoarse,
        labels::AlignmentQuality::kMisaligned}) {
    EXPECT_EQ(labels::ParseAlignmentQuality(labels::AlignmentQualityName(q)), q);
  }
  EXPECT_FALSE(labels::ParseAlignmentQuality("splendid"));
  EXPECT_FALSE(labels::ParseAlignmentQuality("Precise"));
}

TEST(Label, TheLatestLabelOfEachPairCountsAndClearedOnesDrop) {
  const std::vector<labels::Label> history = {
      Quality(1, 1, 0, "precise"), Quality(2, 1, 1, "coarse"),  Quality(3, 1, 0, "misaligned"),
      Quality(4, 2, 0, "precise"), Quality(5, 1, 1, "cleared"), Quality(6, 1, 2, "coarse")};
  const std::vector<labels::Label> latest = labels::LatestLabels(history);
  ASSERT_EQ(latest.size(), 3u);
  EXPECT_EQ(latest[0].id, 3);  // history order
  EXPECT_EQ(latest[1].id, 4);
  EXPECT_EQ(latest[2].id, 6);
  const labels::QualityCounts c1 = labels::CountQualities(latest, 1);
  EXPECT_EQ(c1.precise, 0);
  EXPECT_EQ(c1.coarse, 1);
  EXPECT_EQ(c1.misaligned, 1);
  EXPECT_EQ(labels::CountQualities(latest, 2).precise, 1);
  EXPECT_EQ(labels::CountQualities(latest, 3).total(), 0);
}

TEST(Label, CoarseTruthIsKeyedByReferenceFrameAndTargetSurvey) {
  labels::Label a;
  a.kind = labels::LabelKind::kCoarseTruth;
  a.a_survey = "140616";
  a.b_survey = "140707";
  a.a_seq = 10;
  a.b_seq = 12;
  a.value = "confirmed";
  a.id = 1;
  labels::Label b = a;
  b.id = 2;
  b.b_seq = 13;  // corrected
  labels::Label c = a;
  c.id = 3;
  c.a_seq = 11;
  const auto latest = labels::LatestLabels({a, b, c});
  ASSERT_EQ(latest.size(), 2u);
  EXPECT_EQ(latest[0].b_seq, 13);
  EXPECT_EQ(latest[1].a_seq, 11);
}

TEST(Label, ValidationNamesTheField) {
  labels::Label l = Quality(0, 1, 0, "splendid");
  try {
    labels::ValidateLabel(l);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "label (quality): value 'splendid' is not precise, coarse, misaligned or cleared");
  }
  l.value = "precise";
  l.pair = -1;
  EXPECT_THROW(labels::ValidateLabel(l), Error);
  l.pair = 0;
  EXPECT_NO_THROW(labels::ValidateLabel(l));
  labels::Label m = Quality(0, 1, 0, "matched");
  m.kind = labels::LabelKind::kCorrespondence;
  m.a_width = m.b_width = 352;
  m.a_height = m.b_height = 240;
  EXPECT_THROW(labels::ValidateLabel(m), Error);  // no point
  m.points = {{10, 20, 400, 30}};
  EXPECT_THROW(labels::ValidateLabel(m), Error);  // outside b
  m.points = {{10, 20, 300, 30}};
  EXPECT_NO_THROW(labels::ValidateLabel(m));
}

TEST(Label, StudyTimesDropInterruptedLabelsPastThreeMinutes) {
  std::vector<labels::Label> labels;
  for (double s : {5.0, 31.0, 179.9, 180.0, 181.0, 900.0}) {
    labels::Label l = Quality(0, 1, 0, "matched");
    l.kind = labels::LabelKind::kCorrespondence;
    l.seconds = s;
    labels.push_back(l);
  }
  int interrupted = 0;
  const auto times = labels::StudyTimes(labels, labels::LabelKind::kCorrespondence,
                                        labels::LabelTimeOptions(), &interrupted);
  EXPECT_EQ(times, (std::vector<double>{5.0, 31.0, 179.9, 180.0}));
  EXPECT_EQ(interrupted, 2);
  EXPECT_TRUE(
      labels::StudyTimes(labels, labels::LabelKind::kQuality, labels::LabelTimeOptions()).empty());
}

TEST(Label, StudyDisplacementsOfMatchedPointsAtOneScale) {
  labels::Label matched;
  matched.kind = labels::LabelKind::kCorrespondence;
  matched.value = "matched";
  matched.a_width = 704, matched.a_height = 480, matched.b_width = 352, matched.b_height = 240;
  matched.points = {{10, 10, 8, 5}, {100, 50, 50, 25}};  // b at half size: (16, 10), (100, 50)
  labels::Label failed = matched;
  failed.value = "failed";
  const std::vector<double> d = labels::StudyDisplacements({matched, failed});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_DOUBLE_EQ(d[0], 6.0);
  EXPECT_DOUBLE_EQ(d[1], 0.0);
}

TEST(Label, NowIsIso8601Utc) {
  const std::string now = labels::NowIso8601();
  ASSERT_EQ(now.size(), 24u) << now;
  EXPECT_EQ(now[10], 'T');
  EXPECT_EQ(now.back(), 'Z');
}

}  // namespace
}  // namespace rivage
