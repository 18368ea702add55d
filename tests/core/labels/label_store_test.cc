#include "core/labels/label_store.h"

#include <gtest/gtest.h>

#include "core/labels/label_io.h"
#include "core/project/project.h"
#include "core/project/schema.h"
#include "core/project/sqlite.h"
#include "core/util/error.h"
#include "tests/support/label_project.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {
using project::Project;
using testing::PopulateLabelProject;
using testing::TempDir;

template <typename F>
std::string ErrorOf(F&& fn) {
  return testing::ErrorMessageOf(fn);
}

labels::Label Quality(int64_t comparison, int pair, const std::string& value) {
  labels::Label l;
  l.kind = labels::LabelKind::kQuality;
  l.comparison = comparison;
  l.pair = pair;
  l.value = value;
  return l;
}

TEST(LabelStore, LabelsAreCompletedFromThePairAndCounted) {
  TempDir dir;
  Project p = Project::Create(dir / "p.rivage");
  const int64_t c = PopulateLabelProject(&p, 3);
  labels::LabelStore store(&p);
  EXPECT_EQ(p.SchemaVersion("labels"), labels::LabelsSchema().latest());
  const int64_t id = store.AddLabel(Quality(c, 1, "precise"));
  EXPECT_GT(id, 0);
  store.AddLabel(Quality(c, 1, "coarse"));
  EXPECT_EQ(store.CountLabels(), 2);
  const auto labels = store.Labels(c);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].a_survey, "140616");
  EXPECT_EQ(labels[0].b_seq, 201);
  EXPECT_FALSE(labels[0].created_at.empty());
  EXPECT_EQ(labels::CountQualities(labels::LatestLabels(labels), c).coarse, 1);
  EXPECT_EQ(ErrorOf([&] { store.AddLabel(Quality(c, 3, "precise")); }),
            "comparison " + std::to_string(c) + " has no pair 3 (3 pairs)");
  EXPECT_EQ(ErrorOf([&] { store.AddLabel(Quality(c + 1, 0, "precise")); }),
            "comparison " + std::to_string(c + 1) + " does not exist");
  EXPECT_EQ(store.CountLabels(), 2);
}

TEST(LabelStore, UndoStackIsPersistedAndHistoryAppendOnly) {
  TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t c = 0;
  {
    Project p = Project::Create(path);
    c = PopulateLabelProject(&p, 2);
    labels::LabelStore store(&p);
    labels::LabelAction first{0, "pair 0", Quality(c, 0, labels::kLabelCleared),
                              Quality(c, 0, "precise")};
    labels::LabelAction second{1, "pair 0", Quality(c, 0, "precise"), Quality(c, 0, "misaligned")};
    store.PushAction("quality:1", first);
    store.PushAction("quality:1", second);
    store.UndoAction("quality:1", 1);
    EXPECT_EQ(labels::LatestLabels(store.Labels(c))[0].value, "precise");
  }
  Project p = Project::Open(path);
  labels::LabelStore store(&p);
  const labels::PersistedStack stack = store.LoadStack("quality:1");
  ASSERT_EQ(stack.actions.size(), 2u);
  EXPECT_EQ(stack.index, 1);
  EXPECT_EQ(stack.actions[1].after.value, "misaligned");
  store.RedoAction("quality:1", 1);
  EXPECT_EQ(labels::LatestLabels(store.Labels(c))[0].value, "misaligned");
  store.UndoAction("quality:1", 1);
  store.UndoAction("quality:1", 0);
  EXPECT_TRUE(labels::LatestLabels(store.Labels(c)).empty());
  EXPECT_EQ(store.CountLabels(), 6);  // nothing was deleted
  // A new action after undoing drops the redo tail, as QUndoStack does.
  store.PushAction("quality:1",
                   {0, "pair 1", Quality(c, 1, labels::kLabelCleared), Quality(c, 1, "coarse")});
  EXPECT_EQ(store.LoadStack("quality:1").actions.size(), 1u);
  EXPECT_EQ(p.CheckIntegrity(), "ok");
}

TEST(LabelStore, AnnotationsCategoriesAndCandidates) {
  TempDir dir;
  Project p = Project::Create(dir / "p.rivage");
  const int64_t c = PopulateLabelProject(&p, 2);
  labels::LabelStore store(&p);
  changes::Annotation a;
  a.comparison = c;
  a.pair = 1;
  a.polygon = changes::ParsePolygon("10,10 50,10 50,40");
  a.image_width = 352;
  a.image_height = 240;
  a.category = "beaver_dam";
  a.note = "new";
  a.severity = 3;
  a.place = {1.5, 2.5, NAN};
  const int64_t id = store.AddAnnotation(a);
  const auto back = store.Annotations(c);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, id);
  EXPECT_EQ(back[0].polygon, a.polygon);
  EXPECT_EQ(back[0].survey, "140616");
  EXPECT_EQ(back[0].frame_seq, 101);
  EXPECT_EQ(back[0].place.x(), 1.5);
  EXPECT_TRUE(std::isnan(back[0].place.z()));
  EXPECT_EQ(store.Categories().back(), "beaver_dam");
  EXPECT_EQ(store.CountAnnotations(), 1);
  a.pair = 9;
  EXPECT_EQ(ErrorOf([&] { store.AddAnnotation(a); }),
            "comparison " + std::to_string(c) + " has no pair 9");

  changes::ChangeCandidate k;
  k.pair = 0;
  k.bbox = {1, 2, 30, 40};
  k.score = 7.5;
  k.cells = 3;
  store.StoreCandidates(c, {k});
  auto stored = store.Candidates(c);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].bbox, k.bbox);
  store.SetCandidateStatus(stored[0].id, "rejected");
  store.StoreCandidates(c, {k});  // a re-run replaces the open ones, keeps the decided
  stored = store.Candidates(c);
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[0].status == "rejected" || stored[1].status == "rejected", true);
}

TEST(LabelStore, ANewerLabelsModuleIsAClearError) {
  TempDir dir;
  const std::string path = dir / "p.rivage";
  {
    Project p = Project::Create(path);
    labels::LabelStore store(&p);
  }
  {
    sql::Database db(path, sql::Database::Access::kReadWrite);
    db.Exec("UPDATE rivage_schema SET version = 99 WHERE module = 'labels'");
  }
  Project p = Project::Open(path);
  EXPECT_NE(ErrorOf([&] { labels::LabelStore store(&p); }).find("99"), std::string::npos);
}

}  // namespace
}  // namespace rivage
