// Annotations of a project's pairs as the CLI and the workstation store them: frame, image
// size and 3D place filled in; a suggested candidate accepted into an annotation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/align/align_eval.h"
#include "core/export/project_export.h"
#include "core/labels/coarse_truth.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/survey/survey_loader.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/image_io.h"
#include "tests/support/label_project.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using changes::Annotation;
using changes::ChangeCandidate;
using exports::AcceptCandidate;
using exports::AnnotatePair;
using exports::ComparisonScene;
using exports::ExportProject;
using labels::CoarseStartFrame;
using labels::CoarseStartOptions;
using labels::Label;
using labels::LabelKind;
using labels::LabelStore;

int64_t MakeProject(project::Project* p, const testing::TempDir& dir) {
  return testing::PopulateSampleProject(p, dir, 2);
}

TEST(AnnotatePair, FillsFrameSizeAndPlace) {
  testing::TempDir dir;
  project::Project p = project::Project::Create(dir / "p.rivage");
  const int64_t c = MakeProject(&p, dir);
  Annotation a;
  a.comparison = c;
  a.pair = 1;
  a.image = 'b';
  a.polygon = {{100, 100}, {200, 100}, {200, 180}};
  a.category = "fallen_tree";
  const int64_t id = AnnotatePair(p, a);
  const std::vector<Annotation> stored = LabelStore(&p).Annotations(c);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].id, id);
  EXPECT_EQ(stored[0].frame_seq, 5785);  // image b of pair 1
  EXPECT_EQ(stored[0].survey, "140120");
  EXPECT_EQ(stored[0].image_width, 704);
  EXPECT_EQ(stored[0].image_height, 480);
  ASSERT_TRUE(stored[0].place.allFinite());
  // The place projects back onto the polygon's centre in its own frame, and is not seen
  // from behind (another frame of the same place sees it; a far point is hidden).
  const ComparisonScene scene(p, c);
  const auto pixel = scene.PixelOf('b', 5785, stored[0].place);
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 150, 1.0);
  EXPECT_NEAR(pixel->y(), 140, 1.0);
  EXPECT_FALSE(scene.PixelOf('b', 5785, stored[0].place, 0.5).has_value());
  // Its outline: as drawn on its own frame; on the pair's other image (the other survey's
  // frame of the place) reprojected, around where its place projects there; none for an
  // annotation of a survey the comparison does not hold.
  const auto own = scene.OutlineIn(stored[0], 'b', 5785);
  ASSERT_TRUE(own.has_value());
  ASSERT_EQ(own->size(), 3u);
  EXPECT_NEAR((*own)[1].x(), 200, 1e-9);
  const auto other = scene.OutlineIn(stored[0], 'a', 5784);
  const auto centre = scene.PixelOf('a', 5784, stored[0].place);
  ASSERT_TRUE(other.has_value() && centre.has_value());
  ASSERT_GE(other->size(), 3u);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const Eigen::Vector2d& v : *other) {
    min_x = std::min(min_x, v.x()), max_x = std::max(max_x, v.x());
    min_y = std::min(min_y, v.y()), max_y = std::max(max_y, v.y());
  }
  EXPECT_GT(max_x - min_x, 20.0);  // a polygon, not a point
  EXPECT_GT(centre->x(), min_x - 40);
  EXPECT_LT(centre->x(), max_x + 40);
  EXPECT_GT(centre->y(), min_y - 40);
  EXPECT_LT(centre->y(), max_y + 40);
  Annotation elsewhere = stored[0];
  elsewhere.survey = "990101";
  EXPECT_FALSE(scene.OutlineIn(elsewhere, 'a', 5784).has_value());

  a.pair = 2;
  EXPECT_NE(testing::ErrorMessageOf([&] { AnnotatePair(p, a); }).find("has no pair 2"),
            std::string::npos);
  a.pair = 0;
  a.polygon = {{100, 100}, {800, 100}, {200, 180}};  // outside the 704-pixel-wide image
  EXPECT_FALSE(testing::ErrorMessageOf([&] { AnnotatePair(p, a); }).empty());
  EXPECT_EQ(LabelStore(&p).CountAnnotations(), 1);
}

TEST(AcceptCandidate, MakesAnAnnotationOfItsBoxAndMarksItAccepted) {
  testing::TempDir dir;
  project::Project p = project::Project::Create(dir / "p.rivage");
  const int64_t c = MakeProject(&p, dir);
  LabelStore store(&p);
  ChangeCandidate candidate;
  candidate.pair = 1;
  candidate.bbox = cv::Rect(40, 50, 30, 20);
  candidate.score = 7;
  store.StoreCandidates(c, {candidate});
  const int64_t candidate_id = store.Candidates(c).at(0).id;

  Annotation details;
  details.category = "object_added";
  details.note = "a buoy";
  details.severity = 2;
  const int64_t id = AcceptCandidate(p, c, candidate_id, details);
  const std::vector<Annotation> stored = store.Annotations(c);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].id, id);
  EXPECT_EQ(stored[0].candidate, candidate_id);
  EXPECT_EQ(stored[0].pair, 1);
  EXPECT_EQ(stored[0].frame_seq, 5784);
  EXPECT_EQ(stored[0].note, "a buoy");
  EXPECT_EQ(stored[0].severity, 2);
  EXPECT_EQ(stored[0].BoundingBox(), cv::Rect2d(40, 50, 30, 20));
  EXPECT_EQ(store.Candidates(c).at(0).status, "accepted");

  EXPECT_NE(testing::ErrorMessageOf([&] {
              AcceptCandidate(p, c, candidate_id + 5, details);
            }).find("no change candidate"),
            std::string::npos);
  EXPECT_EQ(store.CountAnnotations(), 1);
}

// The warp of every pair: pair 0's reference image with a red block planted in it.
void WritePlantedWarp(project::Project& p, int64_t c) {
  const ComparisonScene scene(p, c);
  for (const Frame& f : scene.a().frames) {
    if (f.seq != 5783) continue;
    cv::Mat image = ReadImage(scene.a().ImagePath(f));
    cv::rectangle(image, cv::Rect(300, 200, 80, 60), cv::Scalar(0, 0, 255), cv::FILLED);
    WriteImage(p.CachePath("warped.png"), image);
  }
}

// Suggest checks its feedback before each pair and stores only a whole run: cancelled at the
// second pair, the candidates of the run before are untouched.
TEST(SuggestComparisonChanges, ACancelMidWayStoresNothing) {
  testing::TempDir dir;
  project::Project p = project::Project::Create(dir / "p.rivage");
  const int64_t c = testing::PopulateSampleProject(&p, dir, 3);
  WritePlantedWarp(p, c);
  LabelStore store(&p);
  const auto first = exports::SuggestComparisonChanges(p, c, {});
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first[0].pair, 0);  // the planted block is the strongest
  std::vector<std::string> messages;
  Feedback feedback([&](double, const std::string& message) {
    messages.push_back(message);
    if (message == "pair 2 of 3") feedback.Cancel();
  });
  // Stands in for a re-run: it would replace the open candidates.
  EXPECT_THROW(exports::SuggestComparisonChanges(p, c, {}, &feedback), Cancelled);
  EXPECT_EQ(messages, (std::vector<std::string>{"pair 1 of 3", "pair 2 of 3"}));
  const auto after = store.Candidates(c);
  ASSERT_EQ(after.size(), first.size());
  for (size_t i = 0; i < after.size(); ++i) EXPECT_EQ(after[i].id, first[i].id);
  EXPECT_EQ(p.CheckIntegrity(), "ok");
}

TEST(CoarseTruth, StartsClosestByGpsAndCompassAndExportsForAlignEval) {
  testing::TempDir dir;
  project::Project p = project::Project::Create(dir / "p.rivage");
  MakeProject(&p, dir);
  ImportReport report;
  const Survey a = LoadSurvey(dir / "data/140106", &report);
  Survey b = LoadSurvey(dir / "data/140120", &report);
  // The same track: each frame starts at a frame of the same place.
  for (const int i : {0, 200, 420}) {
    const int start = CoarseStartFrame(a, a.frames[i], b);
    ASSERT_GE(start, 0);
    EXPECT_DOUBLE_EQ(b.frames[start].x, a.frames[i].x);
    EXPECT_DOUBLE_EQ(b.frames[start].y, a.frames[i].y);
  }
  // The compass counts: with every other frame looking the other way, the one frame looking
  // the same way wins, however far.
  Survey reversed = b;
  for (size_t f = 0; f < reversed.frames.size(); ++f)
    if (f != 50) reversed.frames[f].theta += M_PI;
  EXPECT_EQ(CoarseStartFrame(a, a.frames[400], reversed), 50);
  EXPECT_NE(testing::ErrorMessageOf([&] {
              CoarseStartOptions bad;
              bad.max_angle_deg = 0;
              CoarseStartFrame(a, a.frames[0], b, bad);
            }).find("max_angle_deg"),
            std::string::npos);

  // Confirmed labels (the latest per reference frame counts) export in align-eval's format.
  LabelStore store(&p);
  for (const auto& [fa, fb] : {std::pair{10, 12}, {20, 25}, {10, 11}}) {
    Label l;
    l.kind = LabelKind::kCoarseTruth;
    l.a_survey = "140106";
    l.b_survey = "140120";
    l.a_seq = a.frames[fa].seq;
    l.b_seq = b.frames[fb].seq;
    l.start_b_seq = b.frames[fa].seq;
    l.value = "confirmed";
    l.seconds = 4.5;
    store.AddLabel(l);
  }
  ExportProject(p, dir / "ex");
  const align::Reference reference =
      align::ReadReferenceLabels(dir / "ex/coarse_truth_140106_140120.csv", a, b);
  ASSERT_EQ(reference.size(), 2u);
  EXPECT_EQ(reference.at(a.frames[10].seq), b.frames[11].seq);
  EXPECT_EQ(reference.at(a.frames[20].seq), b.frames[25].seq);
}

}  // namespace
}  // namespace rivage
