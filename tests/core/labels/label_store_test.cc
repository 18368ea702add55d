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

labels::LabelAction Action(int position, const std::string& text, const labels::Label& before,
                           const labels::Label& after) {
  labels::LabelAction a;
  a.position = position;
  a.text = text;
  a.before = before;
  a.after = after;
  return a;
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
    const auto first =
        Action(0, "pair 0", Quality(c, 0, labels::kLabelCleared), Quality(c, 0, "precise"));
    const auto second = Action(1, "pair 0", Quality(c, 0, "precise"), Quality(c, 0, "misaligned"));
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
  store.PushAction("quality:1", Action(0, "pair 1", Quality(c, 1, labels::kLabelCleared),
                                       Quality(c, 1, "coarse")));
  EXPECT_EQ(store.LoadStack("quality:1").actions.size(), 1u);
  EXPECT_EQ(p.CheckIntegrity(), "ok");
}

changes::Annotation Drawn(int64_t comparison, int pair) {
  changes::Annotation a;
  a.comparison = comparison;
  a.pair = pair;
  a.polygon = changes::ParsePolygon("10,10 50,10 50,40");
  a.image_width = 352;
  a.image_height = 240;
  a.category = "fallen_tree";
  a.note = "on the path";
  a.severity = 2;
  a.place = {1.5, 2.5, NAN};
  a.author = "ann";
  return a;
}

// Draw, edit, delete an annotation, accept and reject suggestions: each undone and redone in
// the file, the stack and its changes read back after reopening, every step logged.
TEST(LabelStore, EveryKindOfActionIsUndoneRedoneAndPersisted) {
  using labels::AnnotationChange;
  using labels::CandidateChange;
  using labels::kWindowStack;
  using labels::LabelAction;
  TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t c = 0, drawn = 0, strong = 0, weak = 0;
  {
    Project p = Project::Create(path);
    c = PopulateLabelProject(&p, 2);
    labels::LabelStore store(&p);
    changes::ChangeCandidate k;
    k.pair = 1;
    k.bbox = {5, 6, 20, 30};
    k.score = 9;
    changes::ChangeCandidate w = k;
    w.score = 4;
    store.StoreCandidates(c, {k, w});
    strong = store.Candidates(c)[0].id;
    weak = store.Candidates(c)[1].id;

    // 0: drawn.
    LabelAction draw;
    draw.position = 0;
    draw.text = "draw";
    draw.annotation = AnnotationChange{std::nullopt, Drawn(c, 0)};
    const LabelAction stored = store.PushAction(kWindowStack, draw);
    ASSERT_TRUE(stored.annotation && stored.annotation->after);
    drawn = stored.annotation->after->id;
    EXPECT_GT(drawn, 0);
    EXPECT_FALSE(stored.annotation->after->created_at.empty());
    ASSERT_EQ(store.Annotations(c).size(), 1u);
    store.UndoAction(kWindowStack, 0, "bob");
    EXPECT_TRUE(store.Annotations(c).empty());
    EXPECT_EQ(store.CountAnnotations(), 0);
    EXPECT_FALSE(store.FindAnnotation(drawn));
    store.RedoAction(kWindowStack, 0);
    ASSERT_TRUE(store.FindAnnotation(drawn));  // the same annotation, not a copy
    EXPECT_EQ(store.Annotations(c).size(), 1u);

    // 1: edited (a new category, added with it).
    LabelAction edit;
    edit.position = 1;
    edit.text = "edit";
    changes::Annotation after = *store.FindAnnotation(drawn);
    after.category = "beaver_dam";
    after.note = "a dam";
    after.severity = 3;
    edit.annotation = AnnotationChange{store.FindAnnotation(drawn), after};
    store.PushAction(kWindowStack, edit);
    EXPECT_EQ(store.FindAnnotation(drawn)->category, "beaver_dam");
    store.UndoAction(kWindowStack, 1);
    EXPECT_EQ(store.FindAnnotation(drawn)->category, "fallen_tree");
    EXPECT_EQ(store.FindAnnotation(drawn)->note, "on the path");
    EXPECT_EQ(store.FindAnnotation(drawn)->severity, 2);
    store.RedoAction(kWindowStack, 1);
    EXPECT_EQ(store.FindAnnotation(drawn)->severity, 3);

    // 2: accepted (an annotation and the candidate, one action); 3: rejected.
    LabelAction accept;
    accept.position = 2;
    accept.text = "accept";
    changes::Annotation of = Drawn(c, 1);
    of.candidate = strong;
    accept.annotation = AnnotationChange{std::nullopt, of};
    accept.candidate = CandidateChange{strong, "open", "accepted"};
    store.PushAction(kWindowStack, accept);
    LabelAction reject;
    reject.position = 3;
    reject.text = "reject";
    reject.candidate = CandidateChange{weak, "open", "rejected"};
    store.PushAction(kWindowStack, reject);
    EXPECT_EQ(store.FindCandidate(strong)->status, "accepted");
    EXPECT_EQ(store.FindCandidate(weak)->status, "rejected");
    EXPECT_EQ(store.Annotations(c).size(), 2u);
    store.UndoAction(kWindowStack, 3);
    store.UndoAction(kWindowStack, 2);
    EXPECT_EQ(store.FindCandidate(strong)->status, "open");
    EXPECT_EQ(store.FindCandidate(weak)->status, "open");
    EXPECT_EQ(store.Annotations(c).size(), 1u);
  }
  // Reopened: the stack with every change, index 2; redo and undo go on.
  Project p = Project::Open(path);
  labels::LabelStore store(&p);
  const labels::PersistedStack stack = store.LoadStack(kWindowStack);
  ASSERT_EQ(stack.actions.size(), 4u);
  EXPECT_EQ(stack.index, 2);
  ASSERT_TRUE(stack.actions[0].annotation && stack.actions[0].annotation->after);
  EXPECT_FALSE(stack.actions[0].annotation->before);
  EXPECT_EQ(stack.actions[0].annotation->after->id, drawn);
  EXPECT_EQ(stack.actions[0].annotation->after->polygon, Drawn(c, 0).polygon);
  EXPECT_TRUE(std::isnan(stack.actions[0].annotation->after->place.z()));
  EXPECT_EQ(stack.actions[1].annotation->before->category, "fallen_tree");
  ASSERT_TRUE(stack.actions[2].candidate);
  EXPECT_EQ(stack.actions[2].candidate->after, "accepted");
  EXPECT_FALSE(stack.actions[3].HasLabel());
  store.RedoAction(kWindowStack, 2);
  EXPECT_EQ(store.FindCandidate(strong)->status, "accepted");
  const auto annotations = store.Annotations(c);
  ASSERT_EQ(annotations.size(), 2u);
  EXPECT_EQ(annotations[1].candidate, strong);
  store.UndoAction(kWindowStack, 2);
  store.UndoAction(kWindowStack, 1);
  store.UndoAction(kWindowStack, 0);
  EXPECT_EQ(store.CountAnnotations(), 0);

  // 4 do, 7 undo, 3 redo; bob's undo is his.
  const auto log = store.ActionLog();
  ASSERT_EQ(log.size(), 14u);
  EXPECT_EQ(log[0].op, "do");
  EXPECT_EQ(log[0].author, "ann");
  EXPECT_EQ(log[1].op, "undo");
  EXPECT_EQ(log[1].author, "bob");
  EXPECT_EQ(log[1].text, "draw");
  EXPECT_FALSE(log[1].at.empty());
  EXPECT_EQ(p.CheckIntegrity(), "ok");
}

TEST(LabelStore, AnActionOfNothingAndAnUnknownAnnotationAreRefused) {
  TempDir dir;
  Project p = Project::Create(dir / "p.rivage");
  const int64_t c = PopulateLabelProject(&p, 1);
  labels::LabelStore store(&p);
  labels::LabelAction nothing;
  EXPECT_EQ(ErrorOf([&] { store.PushAction("s", nothing); }),
            "undo stack 's': an action must change a label, an annotation or a candidate");
  labels::LabelAction edit;
  changes::Annotation a = Drawn(c, 0);
  a.id = 42;
  edit.annotation = labels::AnnotationChange{a, a};
  EXPECT_EQ(ErrorOf([&] { store.PushAction("s", edit); }), "no annotation 42");
  EXPECT_TRUE(store.LoadStack("s").actions.empty());  // the transaction rolled back
  EXPECT_TRUE(store.ActionLog().empty());
}

// LabelActionFor: the previous label of the target is what undo stores again.
TEST(LabelStore, ALabelActionUndoesToTheTargetsPreviousLabel) {
  using labels::Label;
  std::vector<Label> history;
  Label truth;
  truth.kind = labels::LabelKind::kCoarseTruth;
  truth.a_survey = "140616";
  truth.b_survey = "140707";
  truth.a_seq = 100;
  truth.b_seq = 204;
  truth.value = "confirmed";
  truth.id = 3;
  history.push_back(truth);
  Label other = truth;
  other.a_seq = 101;
  other.id = 4;
  history.push_back(other);
  Label again = truth;
  again.b_seq = 207;
  const auto action = labels::LabelActionFor(history, again, "truth");
  EXPECT_EQ(action.before.b_seq, 204);
  EXPECT_EQ(action.before.id, 0);
  EXPECT_EQ(action.after.b_seq, 207);
  Label fresh = truth;
  fresh.a_seq = 150;
  const auto first = labels::LabelActionFor(history, fresh, "truth");
  EXPECT_EQ(first.before.value, labels::kLabelCleared);
  EXPECT_EQ(first.before.a_seq, 150);
}

// Version 1 files: their per-comparison quality stacks become the window's one stack (the
// done actions only), annotations stay.
TEST(LabelStore, Version1StacksBecomeTheWindowsStack) {
  TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t c = 0;
  {
    Project p = Project::Create(path);
    c = PopulateLabelProject(&p, 2);
    project::SchemaModule v1 = labels::LabelsSchema();
    v1.migrations.resize(1);
    p.Migrate(v1);
    p.Write([&](sql::Database& db) {
      const std::string label = labels::LabelsToJson({Quality(c, 0, "precise")});
      const std::string name = "quality:" + std::to_string(c);
      for (int k = 0; k < 3; ++k) {
        db.Prepare(
              "INSERT INTO label_actions(stack, position, text, before, after) "
              "VALUES(?, ?, ?, ?, ?)")
            .Bind(1, name)
            .Bind(2, k)
            .Bind(3, "pair " + std::to_string(k))
            .Bind(4, label)
            .Bind(5, label)
            .Run();
      }
      db.Prepare("INSERT INTO label_stacks(stack, idx) VALUES(?, 2)").Bind(1, name).Run();
    });
  }
  Project p = Project::Open(path);
  labels::LabelStore store(&p);
  EXPECT_EQ(p.SchemaVersion("labels"), 2);
  const labels::PersistedStack stack = store.LoadStack(labels::kWindowStack);
  ASSERT_EQ(stack.actions.size(), 2u);
  EXPECT_EQ(stack.index, 2);
  EXPECT_EQ(stack.actions[1].text, "pair 1");
  EXPECT_EQ(stack.actions[1].after.value, "precise");
  EXPECT_TRUE(store.LoadStack("quality:" + std::to_string(c)).actions.empty());
  store.UndoAction(labels::kWindowStack, 1);
  EXPECT_EQ(store.CountLabels(), 1);
}

TEST(LabelStore, AnnotationsCategoriesAndCandidates) {
  TempDir dir;
  Project p = Project::Create(dir / "p.rivage");
  const int64_t c = PopulateLabelProject(&p, 2);
  labels::LabelStore store(&p);
  changes::Annotation a = Drawn(c, 1);
  a.category = "beaver_dam";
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
