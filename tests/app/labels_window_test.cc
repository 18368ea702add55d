// The labelling and annotation tools in the real workstation window, driven as a person
// would (keys typed on QWERTY and AZERTY, mouse drags on the viewer), checking the widgets
// and what another connection reads from the project file after each action.
#include <gtest/gtest.h>

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>
#include <map>
#include <numeric>

#include "app/gui/comparison_controller.h"
#include "app/gui/label_controller.h"
#include "app/gui/label_undo.h"
#include "app/gui/main_window.h"
#include "core/export/project_export.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/survey/survey.h"
#include "tests/support/label_project.h"
#include "tests/support/qt_app.h"
#include "tests/support/temp_dir.h"
#include "widgets/common/time_cursor.h"
#include "widgets/labels/changes_panel.h"
#include "widgets/labels/coarse_truth_panel.h"
#include "widgets/labels/correspondence_panel.h"
#include "widgets/labels/labeling_panel.h"
#include "widgets/labels/labeling_session.h"
#include "widgets/labels/study_plot.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/tasks/task_progress_widget.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"
#include "widgets/viewers/image_canvas.h"
#include "widgets/viewers/side_by_side_view.h"

namespace rivage {
namespace {

using changes::Annotation;
using changes::ChangeCandidate;
using labels::Label;
using labels::LabelKind;
using labels::LabelStore;
using labels::LatestLabels;

// Surveys 140106 and 140120 (copies of the Symphony sample) and one comparison of three pairs
// (frames 5783..5785 onto 5784..5786), their warps a grey image.
class LabelsWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QStandardPaths::setTestModeEnabled(true);
    testing::App();
    path_ = dir_ / "p.rivage";
    project::Project p = project::Project::Create(path_);
    comparison_ = testing::PopulateSampleProject(&p, dir_, 3);
    QImage warped(704, 480, QImage::Format_RGB32);
    warped.fill(QColor(90, 90, 90));
    ASSERT_TRUE(warped.save(QString::fromStdString(p.CachePath("warped.png"))));
  }

  void Open(MainWindow& window) {
    window.resize(1400, 900);
    window.show();
    window.openPath(QString::fromStdString(path_));
    ASSERT_TRUE(window.tasks()->waitForIdle(20000));
    ASSERT_EQ(window.comparisons()->showPair(comparison_, 0), QString());
    ASSERT_TRUE(WaitFor([&] { return window.comparisons()->pairShown(); }));
  }

  static bool WaitFor(const std::function<bool()>& condition, int timeout_ms = 10000) {
    return testing::WaitFor(condition, timeout_ms);
  }

  // What another process would read now: the latest quality label of each pair ("-": none).
  std::vector<std::string> Stored() {
    project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
    std::vector<std::string> out(3, "-");
    for (const Label& l : LatestLabels(LabelStore(&reader).Labels(comparison_)))
      if (l.kind == LabelKind::kQuality) out[l.pair] = l.value;
    return out;
  }

  // A key as an AZERTY board sends it: the typed character, with a key code that need not
  // match it.
  static void Type(QWidget* w, const QString& text, Qt::Key code = Qt::Key_unknown,
                   Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QKeyEvent press(QEvent::KeyPress, code, modifiers, text);
    QKeyEvent release(QEvent::KeyRelease, code, modifiers, text);
    QApplication::sendEvent(w, &press);
    QApplication::sendEvent(w, &release);
  }

  static void Click(ImageCanvas* canvas, QPointF image_point) {
    const QPointF at = canvas->toWidget(image_point);
    QMouseEvent press(QEvent::MouseButtonPress, at, canvas->mapToGlobal(at), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QMouseEvent release(QEvent::MouseButtonRelease, at, canvas->mapToGlobal(at), Qt::LeftButton,
                        Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &press);
    QApplication::sendEvent(canvas, &release);
  }

  static void Drag(QWidget* w, QPointF from, QPointF to) {
    QMouseEvent press(QEvent::MouseButtonPress, from, w->mapToGlobal(from), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QMouseEvent move(QEvent::MouseMove, to, w->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QMouseEvent release(QEvent::MouseButtonRelease, to, w->mapToGlobal(to), Qt::LeftButton,
                        Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(w, &press);
    QApplication::sendEvent(w, &move);
    QApplication::sendEvent(w, &release);
  }

  // Two suggestions on pair 1, the strong (score 9) then the weak one (4); their ids.
  std::pair<int64_t, int64_t> StoreTwoCandidates() {
    project::Project p = project::Project::Open(path_);
    LabelStore store(&p);
    ChangeCandidate strong, weak;
    strong.pair = 1;
    strong.bbox = cv::Rect(300, 200, 60, 40);
    strong.score = 9;
    weak.pair = 1;
    weak.bbox = cv::Rect(20, 20, 30, 30);
    weak.score = 4;
    store.StoreCandidates(comparison_, {strong, weak});
    const auto stored = store.Candidates(comparison_);
    return {stored.at(0).id, stored.at(1).id};
  }

  testing::TempDir dir_;
  std::string path_;
  int64_t comparison_ = 0;
};

TEST_F(LabelsWindowTest, KeysInTheViewersLabelCommitAndShowTheNextPair) {
  MainWindow window;
  Open(window);
  LabelController* labels = window.labels();
  ASSERT_TRUE(labels->writable());
  EXPECT_EQ(labels->banner(), QString());
  ASSERT_NE(labels->session(), nullptr);
  EXPECT_TRUE(window.showPanel("labels"));
  FlickerView* flicker = window.flicker()->view();

  // AZERTY: "q" sits where QWERTY has "a" and labels nothing; "g" labels whatever the code.
  Type(flicker, "q", Qt::Key_A);
  EXPECT_EQ(Stored(), (std::vector<std::string>{"-", "-", "-"}));
  Type(flicker, "g", Qt::Key_unknown);
  EXPECT_EQ(Stored(), (std::vector<std::string>{"precise", "-", "-"}));  // committed at once
  EXPECT_EQ(window.cursor()->pair(), 1);                                 // the next pair
  ASSERT_TRUE(WaitFor([&] { return window.comparisons()->pairShown(); }));
  // QWERTY, in the side-by-side viewer; caps lock on.
  Type(window.sideBySide()->a(), "C", Qt::Key_C);
  EXPECT_EQ(Stored(), (std::vector<std::string>{"precise", "coarse", "-"}));
  EXPECT_EQ(window.cursor()->pair(), 2);
  Type(flicker, "b", Qt::Key_B);
  EXPECT_EQ(Stored(), (std::vector<std::string>{"precise", "coarse", "misaligned"}));
  EXPECT_EQ(window.cursor()->pair(), 2);  // the last pair stays
  EXPECT_TRUE(labels->qualityPanel()->sharesText().contains("Labelled 3 of 3"))
      << labels->qualityPanel()->sharesText().toStdString();
  EXPECT_TRUE(labels->qualityPanel()->sharesText().contains("precise 1 (33 %)"));

  // Undo (Ctrl+Z) in the viewer withdraws the last label in the file too; redo restores it.
  Type(flicker, QString(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(Stored(), (std::vector<std::string>{"precise", "coarse", "-"}));
  EXPECT_TRUE(labels->qualityPanel()->sharesText().contains("Labelled 2 of 3"));
  Type(flicker, QString(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(Stored(), (std::vector<std::string>{"precise", "coarse", "misaligned"}));
  // Space in the flicker viewer still flips the images (it is not a labelling key there).
  const int phase = flicker->phase();
  Type(flicker, " ", Qt::Key_Space);
  EXPECT_EQ(flicker->phase(), 1 - phase);
  // Browsing to a pair shows its label.
  window.comparisons()->showPair(comparison_, 1);
  EXPECT_EQ(labels->session()->current(), 1);
  EXPECT_TRUE(labels->qualityPanel()->pairText().contains("coarse"));
}

TEST_F(LabelsWindowTest, TheUndoStackSurvivesClosingTheWindow) {
  {
    MainWindow window;
    Open(window);
    Type(window.flicker()->view(), "g");
    Type(window.flicker()->view(), "b");
  }
  MainWindow window;
  Open(window);
  LabelingSession* session = window.labels()->session();
  ASSERT_NE(session, nullptr);
  EXPECT_EQ(session->undoStack()->count(), 2);
  session->undoStack()->undo();
  EXPECT_EQ(Stored(), (std::vector<std::string>{"precise", "-", "-"}));
}

TEST_F(LabelsWindowTest, AnotherWriterMakesTheWindowReadOnlyWithABanner) {
  // The writer's lock held elsewhere (another open file description: as another process).
  project::Project holder = project::Project::Open(path_, project::OpenMode::kReadWrite);
  MainWindow window;
  Open(window);
  LabelController* labels = window.labels();
  EXPECT_FALSE(labels->writable());
  EXPECT_TRUE(labels->banner().contains("open for writing in another process"))
      << labels->banner().toStdString();
  EXPECT_TRUE(labels->banner().contains("disabled"));
  EXPECT_TRUE(window.statusBar()->currentMessage().contains("read-only"))
      << window.statusBar()->currentMessage().toStdString();
  Type(window.flicker()->view(), "g");
  EXPECT_EQ(window.cursor()->pair(), 0);
  EXPECT_EQ(LabelStore(&holder).CountLabels(), 0);
  EXPECT_FALSE(labels->changes()->rectangleButton()->isEnabled());
  EXPECT_TRUE(labels->changes()->status().contains("read-only"))
      << labels->changes()->status().toStdString();
}

TEST_F(LabelsWindowTest, CandidatesAcceptedAndRejectedAnnotationsDrawnAndPlaced) {
  StoreTwoCandidates();
  MainWindow window;
  Open(window);
  LabelController* labels = window.labels();
  ChangesPanel* changes = labels->changes();
  ASSERT_EQ(changes->candidateCount(), 2);
  EXPECT_TRUE(changes->candidateText(0).contains("score 9.0"))
      << changes->candidateText(0).toStdString();

  // Selecting a suggestion shows its pair, with the suggestions drawn dashed on the viewer.
  changes->selectCandidate(changes->candidateText(0).mid(1).section(' ', 0, 0).toLongLong());
  EXPECT_EQ(window.cursor()->pair(), 1);
  ASSERT_TRUE(WaitFor([&] { return window.comparisons()->pairShown(); }));
  FlickerView* flicker = window.flicker()->view();
  int dashed = 0;
  for (const OverlayShape& s : flicker->shapes()) dashed += s.dashed;
  EXPECT_EQ(dashed, 2);

  // Accept the strongest as a new, user-added category; reject the other.
  changes->setCategory("New reeds");
  changes->setSeverity(3);
  changes->acceptButton()->click();
  changes->selectCandidate(changes->candidateText(1).mid(1).section(' ', 0, 0).toLongLong());
  changes->rejectButton()->click();
  {
    project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
    LabelStore store(&reader);
    const auto candidates = store.Candidates(comparison_);
    ASSERT_EQ(candidates.size(), 2u);
    EXPECT_EQ(candidates[0].status, "accepted");
    EXPECT_EQ(candidates[1].status, "rejected");
    const auto annotations = store.Annotations(comparison_);
    ASSERT_EQ(annotations.size(), 1u);
    EXPECT_EQ(annotations[0].category, "new_reeds");
    EXPECT_EQ(annotations[0].severity, 3);
    EXPECT_EQ(annotations[0].BoundingBox(), cv::Rect2d(300, 200, 60, 40));
    const auto categories = store.Categories();
    EXPECT_NE(std::find(categories.begin(), categories.end(), "new_reeds"), categories.end());
  }

  // Draw a rectangle on the flicker viewer (image a).
  changes->setCategory("fallen_tree");
  changes->setNote("across the path");
  changes->rectangleButton()->click();
  Drag(flicker, flicker->toWidget({100, 100}), flicker->toWidget({300, 200}));
  EXPECT_FALSE(changes->rectangleButton()->isChecked());  // one shape per click
  {
    project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
    const auto annotations = LabelStore(&reader).Annotations(comparison_);
    ASSERT_EQ(annotations.size(), 2u);
    const Annotation& a = annotations[1];
    EXPECT_EQ(a.image, 'a');
    EXPECT_EQ(a.pair, 1);
    EXPECT_EQ(a.frame_seq, 5784);
    EXPECT_EQ(a.note, "across the path");
    EXPECT_NEAR(a.BoundingBox().x, 100, 1.0);
    EXPECT_NEAR(a.BoundingBox().y, 100, 1.0);
    EXPECT_NEAR(a.BoundingBox().width, 200, 1.0);
    EXPECT_NEAR(a.BoundingBox().height, 100, 1.0);
    EXPECT_TRUE(a.place.allFinite());
  }
  EXPECT_EQ(changes->annotationCount(), 2);
  EXPECT_EQ(window.mapView()->annotationMarkerCount(), 2);
  int solid = 0;
  for (const OverlayShape& s : flicker->shapes()) solid += !s.dashed;
  EXPECT_EQ(solid, 2);  // both annotations of this frame, as drawn

  // The next frame sees the same places: they are marked there too, where they project.
  window.comparisons()->showPair(comparison_, 2);
  ASSERT_TRUE(WaitFor([&] { return window.comparisons()->pairShown(); }));
  int marked = 0;
  for (const OverlayShape& s : flicker->shapes()) marked += s.text.contains("survey 140106");
  EXPECT_EQ(marked, 2);
}

// What another process reads now of everything the labelling tools store.
struct FileState {
  std::map<int64_t, std::string> annotations;  // id -> category
  std::map<int64_t, std::string> candidates;   // id -> status
  int coarse_truth = 0;                        // latest coarse-truth labels
  std::map<int, std::string> correspondences;  // pair -> latest value
};

// Every kind of labelling action, each undone (Ctrl+Z in the viewer) and redone
// (Ctrl+Shift+Z) in the file, then all undone in reverse order after closing and reopening
// the window: one stack, the order of the actions across the tools.
TEST_F(LabelsWindowTest, EveryActionIsUndoneAndRedoneInTheFileAndAfterReopening) {
  // Plain variables, not a structured binding: C++17 lambdas cannot capture those (clang).
  const std::pair<int64_t, int64_t> candidates = StoreTwoCandidates();
  const int64_t strong = candidates.first, weak = candidates.second;
  const auto read = [&] {
    project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
    LabelStore store(&reader);
    FileState f;
    for (const Annotation& a : store.Annotations(comparison_)) f.annotations[a.id] = a.category;
    for (const ChangeCandidate& c : store.Candidates(comparison_)) f.candidates[c.id] = c.status;
    for (const Label& l : LatestLabels(store.Labels(comparison_))) {
      if (l.kind == LabelKind::kCoarseTruth) ++f.coarse_truth;
      if (l.kind == LabelKind::kCorrespondence) f.correspondences[l.pair] = l.value;
    }
    return f;
  };
  struct Step {
    std::string name;
    std::function<bool(const FileState&)> done;
  };
  std::vector<Step> steps;
  int64_t drawn = 0;
  auto window = std::make_unique<MainWindow>();
  Open(*window);
  LabelController* labels = window->labels();
  ChangesPanel* changes = labels->changes();
  FlickerView* flicker = window->flicker()->view();
  const auto undo = [&] { Type(flicker, QString(), Qt::Key_Z, Qt::ControlModifier); };
  const auto redo = [&] {
    Type(flicker, QString(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  };
  // The step just made is in the file; undone, it is not; redone, it is again.
  const auto check = [&](Step step) {
    SCOPED_TRACE(step.name);
    EXPECT_TRUE(step.done(read()));
    undo();
    EXPECT_FALSE(step.done(read()));
    redo();
    EXPECT_TRUE(step.done(read()));
    steps.push_back(std::move(step));
  };

  changes->setCategory("fallen_tree");
  changes->rectangleButton()->click();
  Drag(flicker, flicker->toWidget({100, 100}), flicker->toWidget({300, 200}));
  ASSERT_EQ(read().annotations.size(), 1u);
  drawn = read().annotations.begin()->first;
  check({"drawn", [&](const FileState& f) { return f.annotations.count(drawn) == 1; }});
  EXPECT_EQ(changes->annotationCount(), 1);  // the list follows the file

  changes->selectAnnotation(drawn);
  EXPECT_EQ(changes->category(), "fallen_tree");  // its details in the fields
  changes->setCategory("erosion");
  changes->editButton()->click();
  check({"edited", [&](const FileState& f) {
           return f.annotations.count(drawn) && f.annotations.at(drawn) == "erosion";
         }});

  changes->selectCandidate(strong);
  ASSERT_TRUE(WaitFor([&] { return window->comparisons()->pairShown(); }));
  changes->acceptButton()->click();
  check({"accepted", [&](const FileState& f) {
           return f.candidates.at(strong) == "accepted" && f.annotations.size() == 2;
         }});
  changes->selectCandidate(weak);
  changes->rejectButton()->click();
  check({"rejected", [&](const FileState& f) { return f.candidates.at(weak) == "rejected"; }});

  changes->selectAnnotation(drawn);
  changes->deleteButton()->click();
  check({"deleted", [&](const FileState& f) { return f.annotations.count(drawn) == 0; }});
  EXPECT_EQ(changes->annotationCount(), 1);

  ASSERT_TRUE(labels->showTab("coarse"));
  Type(labels->coarseTruth(), QString(), Qt::Key_Return);
  check({"coarse truth", [&](const FileState& f) { return f.coarse_truth == 1; }});

  ASSERT_TRUE(labels->showTab("points"));
  CorrespondencePanel* points = labels->correspondences();
  const int pair = window->cursor()->pair();
  points->clickA({100, 100});
  points->clickB({104, 103});
  Type(points, QString(), Qt::Key_Return);
  check({"correspondence", [&](const FileState& f) {
           return f.correspondences.count(pair) && f.correspondences.at(pair) == "matched";
         }});
  points->markFailed();
  check({"failed", [&](const FileState& f) {
           return f.correspondences.count(pair) && f.correspondences.at(pair) == "failed";
         }});
  EXPECT_EQ(labels->undo()->stack()->count(), static_cast<int>(steps.size()));

  // Closed and reopened: the same stack; undo goes back through every tool's actions.
  window.reset();
  window = std::make_unique<MainWindow>();
  Open(*window);
  flicker = window->flicker()->view();
  ASSERT_EQ(window->labels()->undo()->stack()->count(), static_cast<int>(steps.size()));
  for (auto step = steps.rbegin(); step != steps.rend(); ++step) {
    SCOPED_TRACE("reopened, " + step->name);
    EXPECT_TRUE(step->done(read()));
    undo();
    EXPECT_FALSE(step->done(read()));
  }
  const FileState f = read();
  EXPECT_TRUE(f.annotations.empty());
  EXPECT_EQ(f.candidates.at(strong), "open");
  EXPECT_EQ(f.candidates.at(weak), "open");
  EXPECT_EQ(f.coarse_truth, 0);
  EXPECT_TRUE(f.correspondences.empty());
  // The history is kept: every label and every undo, by whom, when.
  project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
  LabelStore store(&reader);
  EXPECT_EQ(store.ActionLog().size(), 3 * steps.size() + steps.size());
  EXPECT_EQ(store.ActionLog().back().op, "undo");
  EXPECT_EQ(project::Project::Open(path_, project::OpenMode::kReadOnly).CheckIntegrity(), "ok");
}

// Suggest runs on the window's task engine with the status bar's progress and Cancel:
// cancelled, it stores nothing and the window goes on labelling; run to the end, its
// candidates are listed and drawn.
TEST_F(LabelsWindowTest, SuggestRunsAsATaskThatCancelsAndCompletes) {
  {
    // Every pair's warp: pair 0's own reference with a block planted in it (a change).
    project::Project p = project::Project::Open(path_);
    const exports::ComparisonScene scene(p, comparison_);
    QImage image(QString::fromStdString(scene.a().ImagePath(scene.a().frames.at(0))));
    ASSERT_EQ(scene.a().frames.at(0).seq, 5783);
    ASSERT_FALSE(image.isNull());
    QPainter(&image).fillRect(300, 200, 80, 60, Qt::red);
    ASSERT_TRUE(image.save(QString::fromStdString(p.CachePath("warped.png"))));
  }
  MainWindow window;
  Open(window);
  LabelController* labels = window.labels();
  ChangesPanel* changes = labels->changes();
  const auto stored = [&] {
    project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
    return LabelStore(&reader).Candidates(comparison_).size();
  };
  auto* progress = window.statusBar()->findChild<TaskProgressWidget*>();
  ASSERT_NE(progress, nullptr);

  changes->suggestButton()->click();
  const qint64 task = labels->suggestTask();
  ASSERT_GT(task, 0);
  EXPECT_FALSE(changes->suggestButton()->isEnabled());  // one run at a time
  EXPECT_EQ(window.tasks()->activeCount(), 1);
  // The status bar's Cancel.
  auto* cancel = progress->findChild<QToolButton*>();
  ASSERT_NE(cancel, nullptr);
  cancel->click();
  ASSERT_TRUE(window.tasks()->waitForIdle(20000));
  ASSERT_NE(window.tasks()->status(task), nullptr);
  EXPECT_EQ(window.tasks()->status(task)->state, engine::TaskState::kCancelled);
  EXPECT_EQ(labels->suggestTask(), 0);
  EXPECT_TRUE(changes->status().contains("cancelled")) << changes->status().toStdString();
  EXPECT_TRUE(changes->suggestButton()->isEnabled());
  EXPECT_EQ(stored(), 0u);
  EXPECT_EQ(changes->candidateCount(), 0);
  Type(window.flicker()->view(), "g");  // the window still labels
  EXPECT_EQ(Stored()[0], "precise");

  changes->suggestButton()->click();
  Type(window.flicker()->view(), "c");  // labels while it runs
  EXPECT_EQ(Stored()[1], "coarse");
  bool progressed = false;
  ASSERT_TRUE(WaitFor(
      [&] {
        progressed = progressed || progress->isVisible();
        return labels->suggestTask() == 0;
      },
      30000));
  EXPECT_TRUE(progressed);  // the one progress display showed the run
  EXPECT_TRUE(changes->status().contains("suggestion")) << changes->status().toStdString();
  ASSERT_GT(stored(), 0u);
  EXPECT_EQ(changes->candidateCount(), static_cast<int>(stored()));
  int dashed = 0;
  for (const OverlayShape& s : window.flicker()->view()->shapes()) dashed += s.dashed;
  EXPECT_GT(dashed, 0);  // pair 0's suggestions drawn on its viewer
}

TEST_F(LabelsWindowTest, CoarseTruthByScrollingAndCorrespondencesByClicks) {
  MainWindow window;
  Open(window);
  LabelController* labels = window.labels();
  ASSERT_TRUE(labels->showTab("coarse"));
  CoarseTruthPanel* coarse = labels->coarseTruth();
  EXPECT_EQ(coarse->referenceFrame(), 0);  // pair 0's reference frame, seq 5783
  const int start = coarse->startFrame();
  ASSERT_GE(start, 0);
  // Keys and the wheel scroll the target; Enter confirms and moves the reference on.
  Type(coarse, QString(), Qt::Key_Right);
  Type(coarse, ".", Qt::Key_Period);
  EXPECT_EQ(coarse->targetFrame(), start + 2);
  QWheelEvent wheel(QPointF(10, 10), QPointF(10, 10), QPoint(), QPoint(0, -120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(coarse->findChildren<ImageCanvas*>().at(1), &wheel);
  EXPECT_EQ(coarse->targetFrame(), start + 3);
  Type(coarse, QString(), Qt::Key_Return);
  EXPECT_EQ(coarse->referenceFrame(), 10);
  {
    project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
    const auto stored = LabelStore(&reader).Labels(comparison_);
    ASSERT_EQ(stored.size(), 1u);
    EXPECT_EQ(stored[0].kind, LabelKind::kCoarseTruth);
    EXPECT_EQ(stored[0].a_seq, 5783);
    EXPECT_EQ(stored[0].b_seq, 5783 + start + 3);
    EXPECT_EQ(stored[0].start_b_seq, 5783 + start);
    EXPECT_EQ(stored[0].b_survey, "140120");
  }

  // Correspondences: two points clicked in A then B, saved; the next pair marked failed.
  ASSERT_TRUE(labels->showTab("points"));
  CorrespondencePanel* points = labels->correspondences();
  ASSERT_EQ(points->a()->imageSize(), QSize(704, 480));
  Click(points->a(), {100, 100});
  EXPECT_TRUE(points->pending());
  Click(points->b(), {106, 108});
  points->clickA({200, 150});
  points->clickB({200, 150});
  ASSERT_EQ(points->matches().size(), 2u);
  Type(points, QString(), Qt::Key_Return);
  window.comparisons()->showPair(comparison_, 1);
  points->markFailed();
  {
    project::Project reader = project::Project::Open(path_, project::OpenMode::kReadOnly);
    const auto latest = LatestLabels(LabelStore(&reader).Labels(comparison_));
    std::vector<Label> correspondences;
    for (const Label& l : latest)
      if (l.kind == LabelKind::kCorrespondence) correspondences.push_back(l);
    ASSERT_EQ(correspondences.size(), 2u);
    EXPECT_EQ(correspondences[0].pair, 0);
    EXPECT_EQ(correspondences[0].value, "matched");
    ASSERT_EQ(correspondences[0].points.size(), 2u);
    EXPECT_NEAR(correspondences[0].points[0].b_x, 106, 0.5);
    EXPECT_NEAR(correspondences[0].points[0].b_y, 108, 0.5);
    EXPECT_EQ(correspondences[0].a_width, 704);
    EXPECT_EQ(correspondences[1].pair, 1);
    EXPECT_EQ(correspondences[1].value, "failed");
  }
  // The study's histograms: two displacements (10 px and 0), two label times.
  const auto sum = [](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0);
  };
  EXPECT_EQ(sum(labels->study()->displacementCounts()), 2.0);
  EXPECT_EQ(sum(labels->study()->timeCounts()), 2.0);
}

}  // namespace
}  // namespace rivage
