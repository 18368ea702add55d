// The workstation window on a project with a stored comparison, driven as a user would:
// flicker, flip, next pair, zoom with the lock, the linked crosshair, the map click.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QSettings>
#include <QStandardPaths>
#include <QWheelEvent>
#include <filesystem>

#include "app/gui/comparison_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/shortcuts.h"
#include "core/align/cost_matrix.h"
#include "core/compare/pair_files.h"
#include "core/engine/engine.h"
#include "core/flow/flo_io.h"
#include "core/project/project.h"
#include "tests/support/qt_app.h"
#include "tests/support/temp_dir.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/plots/cost_matrix_view.h"
#include "widgets/tasks/jobs_panel.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/timeline/project_timeline.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"
#include "widgets/viewers/side_by_side_view.h"
#include "widgets/viewers/view_link.h"

namespace rivage {
namespace {

// Two copies of the Symphony sample as surveys 140106 and 140120, and comparison 1 of the
// second onto the first with three pairs: warped images of one colour each, and a flow of
// (+4, 0) at a quarter of the 704x480 images' size.
class WorkstationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QStandardPaths::setTestModeEnabled(true);  // settings of the test, not the user's
    testing::App();
    path_ = dir_ / "p.rivage";
    project::Project p = project::Project::Create(path_);
    for (const char* id : {"140106", "140120", "140203"}) {
      const std::string root = dir_ / (std::string("data/") + id);
      std::filesystem::create_directories(root);
      std::filesystem::copy(testing::SymphonySample(), root,
                            std::filesystem::copy_options::recursive);
      project::SurveyRecord record;
      record.id = id;
      record.root = root;
      record.date = std::string("2014-") + std::string(id + 2, 2) + "-" + (id + 4);
      p.StoreSurvey(record);
    }
    project::ComparisonRecord c = p.FindOrCreateComparison("140106", "140120", "gps", "test");
    c.status = project::ComparisonStatus::kDone;
    p.UpdateComparison(c);
    const QColor colors[3] = {QColor(255, 0, 0), QColor(0, 255, 0), QColor(0, 0, 255)};
    for (int k = 0; k < 3; ++k) {
      const std::string folder = "comparisons/1/" + std::to_string(k) + "/";
      std::filesystem::create_directories(p.CachePath(folder));
      QImage warped(704, 480, QImage::Format_RGB32);
      warped.fill(colors[k]);
      ASSERT_TRUE(warped.save(QString::fromStdString(p.CachePath(folder + "warped.png"))));
      flow::WriteFlo(p.CachePath(folder + "flow.flo"),
                     cv::Mat(120, 176, CV_32FC2, cv::Scalar(4.f, 0.f)));
      project::PairRecord pair;
      pair.comparison = c.id;
      pair.index = k;
      pair.a_seq = 5783 + k;
      pair.b_seq = 5784 + k;
      pair.flow = folder + "flow.flo";
      pair.warp = folder + "warped.png";
      pair.quality = k == 2 ? project::Quality::kMisaligned : project::Quality::kPrecise;
      pair.key = "k" + std::to_string(k);
      p.StorePair(pair);
    }
    // Comparison 2: the third survey onto the first, one pair of the same first frame.
    project::ComparisonRecord c2 = p.FindOrCreateComparison("140106", "140203", "gps", "test");
    const std::string folder = "comparisons/2/0/";
    std::filesystem::create_directories(p.CachePath(folder));
    QImage warped(704, 480, QImage::Format_RGB32);
    warped.fill(Qt::white);
    ASSERT_TRUE(warped.save(QString::fromStdString(p.CachePath(folder + "warped.png"))));
    project::PairRecord pair;
    pair.comparison = c2.id;
    pair.a_seq = 5783;
    pair.b_seq = 5790;
    pair.warp = folder + "warped.png";
    pair.key = "c2";
    p.StorePair(pair);
  }

  // Opens the project in the window and waits until it is loaded.
  void Open(MainWindow& window) {
    window.resize(1400, 900);
    window.show();
    window.openPath(QString::fromStdString(path_));
    ASSERT_TRUE(window.tasks()->waitForIdle(20000));
  }

  static bool WaitFor(const std::function<bool()>& condition, int timeout_ms = 10000) {
    return testing::WaitFor(condition, timeout_ms);
  }

  // A left click (press and release in place) at a widget point.
  static void Click(QWidget* widget, QPointF at) {
    QMouseEvent press(QEvent::MouseButtonPress, at, widget->mapToGlobal(at), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(widget, &press);
    QMouseEvent release(QEvent::MouseButtonRelease, at, widget->mapToGlobal(at), Qt::LeftButton,
                        Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(widget, &release);
  }

  testing::TempDir dir_;
  std::string path_;
};

TEST_F(WorkstationTest, FlickersThePairAndFlipsByKey) {
  MainWindow window;
  Open(window);
  EXPECT_EQ(window.model()->count(), 3);
  ComparisonController* comparisons = window.comparisons();
  ASSERT_EQ(comparisons->showComparison("140106", "140120", 0), QString());
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  FlickerView* flicker = window.flicker()->view();
  ASSERT_EQ(flicker->count(), 2);
  EXPECT_EQ(flicker->phase(), 0);
  EXPECT_EQ(flicker->shownImage().size(), QSize(704, 480));  // the reference frame
  EXPECT_EQ(window.cursor()->pair(), 0);
  EXPECT_EQ(window.cursor()->frame(), 0);          // seq 5783, the survey's first frame
  EXPECT_EQ(window.mapView()->frustumCount(), 3);  // one per pair of the view set

  // Blinking: the shown image alternates with the timer.
  flicker->setPeriodMs(50);
  flicker->setPlaying(true);
  const QImage first = flicker->shownImage();
  ASSERT_TRUE(WaitFor([&] { return flicker->phase() == 1; }, 3000));
  EXPECT_EQ(QColor(flicker->shownImage().pixel(10, 10)), QColor(255, 0, 0));  // pair 0's warp
  ASSERT_TRUE(WaitFor([&] { return flicker->phase() == 0; }, 3000));
  EXPECT_EQ(flicker->shownImage(), first);

  // Space in the viewer pauses and flips.
  flicker->setFocus();
  QKeyEvent space(QEvent::KeyPress, Qt::Key_Space, Qt::NoModifier);
  const int before = flicker->phase();
  QApplication::sendEvent(flicker, &space);
  EXPECT_FALSE(flicker->playing());
  EXPECT_EQ(flicker->phase(), 1 - before);

  // Time-lapse: the reference frame and its registered targets of both comparisons, by date.
  comparisons->setTimeLapse(true);
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  ASSERT_EQ(flicker->count(), 3);
  flicker->setPhase(2);
  EXPECT_EQ(QColor(flicker->shownImage().pixel(10, 10)), QColor(Qt::white));
  comparisons->setTimeLapse(false);
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  EXPECT_EQ(flicker->count(), 2);

  // Next pair (the action's Page Down, or Right in the viewer).
  QKeyEvent right(QEvent::KeyPress, Qt::Key_Right, Qt::NoModifier);
  QApplication::sendEvent(flicker, &right);
  EXPECT_EQ(window.cursor()->pair(), 1);
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  flicker->setPhase(1);
  EXPECT_EQ(QColor(flicker->shownImage().pixel(10, 10)), QColor(0, 255, 0));
  EXPECT_EQ(window.cursor()->frame(), 1);
  for (QAction* action : window.shortcutActions())
    if (action->objectName() == "next_pair") action->trigger();
  EXPECT_EQ(window.cursor()->pair(), 2);
  for (int i = 0; i < 3; ++i) comparisons->next();  // stops at the last pair
  EXPECT_EQ(window.cursor()->pair(), 2);

  // The original target instead of the registered one.
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  window.flicker()->setRegistered(false);
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  flicker->setPhase(1);
  EXPECT_NE(QColor(flicker->shownImage().pixel(10, 10)), QColor(0, 0, 255));
}

TEST_F(WorkstationTest, RefusesUnknownSurveysComparisonsAndPairs) {
  MainWindow window;
  Open(window);
  ComparisonController* comparisons = window.comparisons();
  EXPECT_TRUE(
      comparisons->showComparison("140106", "999999", 0).contains("unknown survey '999999'"));
  EXPECT_TRUE(comparisons->showComparison("140120", "140106", 0)
                  .contains("no comparison of 140106 onto 140120"));
  EXPECT_TRUE(comparisons->showComparison("140106", "140120", 3).contains("has no pair 3"));
  EXPECT_TRUE(comparisons->showPair(42, 0).contains("unknown comparison 42"));
  EXPECT_EQ(window.cursor()->pair(), -1);
}

TEST_F(WorkstationTest, ZoomLockAndTheCrosshairLinkedThroughTheFlow) {
  MainWindow window;
  Open(window);
  ComparisonController* comparisons = window.comparisons();
  ASSERT_EQ(comparisons->showComparison("140106", "140120", 0), QString());
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  // The side-by-side view, a tab behind the flicker, is filled only as it is shown.
  EXPECT_TRUE(window.sideBySide()->a()->imageSize().isEmpty());
  window.showPanel("side");
  ASSERT_TRUE(WaitFor([&] { return comparisons->pairShown(); }));
  EXPECT_EQ(window.sideBySide()->a()->imageSize(), QSize(704, 480));

  // Zoom in the flicker viewer: with zoom + pan locked (the default) both sides follow.
  FlickerView* flicker = window.flicker()->view();
  window.showPanel("flicker");
  QApplication::processEvents();
  const QPointF at(flicker->width() / 3.0, flicker->height() / 3.0);
  QWheelEvent wheel(at, flicker->mapToGlobal(at), QPoint(), QPoint(0, 360), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(flicker, &wheel);
  SideBySideView* side = window.sideBySide();
  EXPECT_GT(flicker->view().zoom, 1.5);
  EXPECT_EQ(side->a()->view(), flicker->view());
  EXPECT_EQ(side->b()->view(), flicker->view());
  // Unlocked, the others stay.
  window.viewLink()->setMode(LockMode::kNone);
  flicker->fitToWindow();
  EXPECT_GT(side->a()->view().zoom, 1.5);
  side->a()->fitToWindow();
  side->b()->fitToWindow();
  window.viewLink()->setMode(LockMode::kZoomPan);

  // The crosshair: A's (100, 50) is flow pixel (24.5, 12), which moves by 4 flow pixels,
  // 16 image pixels: B is marked at (116, 50).
  window.showPanel("side");
  QApplication::processEvents();
  ImageCanvas* a = side->a();
  const QPointF p = a->toWidget(QPointF(100, 50));
  QMouseEvent move(QEvent::MouseMove, p, a->mapToGlobal(p), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(a, &move);
  ASSERT_TRUE(side->b()->marker().has_value());
  EXPECT_NEAR(side->b()->marker()->x(), 116, 0.01);
  EXPECT_NEAR(side->b()->marker()->y(), 50, 0.01);
}

TEST_F(WorkstationTest, TimelinePicksAndTheMapClickMovesTheCursor) {
  MainWindow window;
  Open(window);
  ProjectTimeline* timeline = window.projectTimeline();
  ASSERT_EQ(timeline->surveyAt(timeline->surveyPoint(1)), 1);
  // Picking reference then target on the timeline opens their comparison.
  timeline->setReference(0);
  timeline->setTarget(1);
  EXPECT_EQ(window.cursor()->pair(), 0);
  EXPECT_EQ(window.comparisons()->current()->id, 1);

  TrajectoryMapView* map = window.mapView();
  ASSERT_TRUE(WaitFor([&] { return map->framesRendered() > 0; }));
  const Frame& target = window.model()->survey(0).frames[300];
  const QPointF at = map->toWidget(target.x, target.y);
  Click(map, at);
  ASSERT_GE(window.cursor()->frame(), 0);
  const Frame& picked =
      window.model()->survey(window.cursor()->survey()).frames[window.cursor()->frame()];
  // The frame picked lies where the click was (the boat moves ~0.1 m per frame).
  EXPECT_LT(std::hypot(picked.x - target.x, picked.y - target.y), 0.5);
  EXPECT_NE(window.cursor()->frame(), 0);
}

TEST_F(WorkstationTest, ShowsAnAlignmentsCostMatrixAndOpensTheClickedPair) {
  MainWindow window;
  Open(window);
  ASSERT_EQ(window.comparisons()->showComparison("140106", "140120", 0), QString());
  // The files `rivage-cli align --out DIR` writes: 4 x 4 frames, a diagonal path.
  align::CostMatrix m;
  m.a_seqs = {5783, 5784, 5785, 5786};
  m.b_seqs = {5784, 5785, 5786, 5787};
  m.Resize(4, 4);
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < 4; ++j) m.at(i, j) = std::abs(static_cast<float>(i) - j);
  std::vector<align::PathCell> path;
  for (int i = 0; i < 4; ++i) path.push_back({i, i});
  std::filesystem::create_directories(dir_ / "align");
  align::WriteCostMatrixCsv(dir_ / "align/matrix.csv", m);
  align::WritePathCsv(dir_ / "align/path.csv", m, path);
  bool opened = false;
  QString error;
  QObject::connect(&window, &MainWindow::costMatrixOpened, [&](bool ok, const QString& why) {
    opened = ok;
    error = why;
  });
  window.openCostMatrix(QString::fromStdString(dir_ / "align"));
  ASSERT_TRUE(WaitFor([&] { return opened; })) << error.toStdString();
  QCustomPlot* plot = window.costMatrix()->plot();
  plot->replot();
  // Row 2 is frame 5785 of the reference: pair 2 of the view set.
  const QPointF at(plot->xAxis->coordToPixel(2), plot->yAxis->coordToPixel(2));
  Click(plot, at);
  EXPECT_EQ(window.cursor()->pair(), 2);
  // A folder without matrix.csv is reported, not shown.
  opened = true;
  window.openCostMatrix(QString::fromStdString(dir_.path()));
  ASSERT_TRUE(window.tasks()->waitForIdle(10000));
  EXPECT_FALSE(opened);
  EXPECT_TRUE(error.contains("matrix.csv")) << error.toStdString();
}

TEST_F(WorkstationTest, ShowsTheCostMatrixACompareStoredWithItsAlignment) {
  {
    // What compare stores: the alignment, and its matrix and path in the cache (4 x 3 frames).
    project::Project p = project::Project::Open(path_);
    project::AlignmentRecord record;
    record.a = "140106";
    record.b = "140120";
    record.method = "gps";
    record.options_key = "test";
    align::CostMatrix m;
    m.a_seqs = {5783, 5784, 5785, 5786};
    m.b_seqs = {5784, 5785, 5786};
    m.Resize(4, 3);
    std::vector<align::PathCell> path;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 3; ++j) m.at(i, j) = static_cast<float>(i + j);
      path.push_back({i, std::min(i, 2)});
      record.matches.push_back({m.a_seqs[i], m.b_seqs[std::min(i, 2)], 0.0});
    }
    const int64_t id = p.StoreAlignment(record);
    compare::WriteAlignmentFiles(p.CachePath(compare::AlignmentFilesDir(id)), m, path);
    project::ComparisonRecord c = *p.FindComparison(1);
    c.alignment = id;
    p.UpdateComparison(c);
  }
  MainWindow window;
  Open(window);
  ASSERT_EQ(window.comparisons()->showComparison("140106", "140120", 1), QString());
  window.showPanel("matrix");
  QCustomPlot* plot = window.costMatrix()->plot();
  auto* map = qobject_cast<QCPColorMap*>(plot->plottable(0));
  ASSERT_NE(map, nullptr);
  // Read in the background: the whole matrix, not only the path.
  ASSERT_TRUE(WaitFor([&] { return map->data()->keySize() == 4; }));
  EXPECT_EQ(map->data()->valueSize(), 3);
  EXPECT_DOUBLE_EQ(map->data()->cell(3, 1), 4.0);
  // Pair 1 (a_seq 5784, b_seq 5785) is marked at row 1, column 1.
  auto* current = qobject_cast<QCPGraph*>(plot->plottable(2));
  ASSERT_EQ(current->data()->size(), 1);
  EXPECT_EQ(current->data()->begin()->key, 1);
  EXPECT_EQ(current->data()->begin()->value, 1);
  plot->replot();
  // Row 2 is frame 5785 of the reference: pair 2 of the view set.
  const QPointF at(plot->xAxis->coordToPixel(2), plot->yAxis->coordToPixel(2));
  Click(plot, at);
  EXPECT_EQ(window.cursor()->pair(), 2);
}

TEST_F(WorkstationTest, StartsCancelsAndRestartsAComparisonWithoutBlocking) {
  MainWindow window;
  Open(window);
  bool finished = false, cancelled = false;
  QString error;
  QObject::connect(&window, &MainWindow::comparisonFinished,
                   [&](bool, bool was_cancelled, const QString& why) {
                     finished = true;
                     cancelled = was_cancelled;
                     error = why;
                   });
  // Nothing picked: refused with a message, nothing started.
  window.startComparison();
  EXPECT_FALSE(window.comparisonRunning());
  for (int attempt = 0; attempt < 2; ++attempt) {  // start, cancel; then the restart
    window.projectTimeline()->setReference(1);
    window.projectTimeline()->setTarget(0);
    finished = false;
    const int jobs_before = window.jobs()->jobCount();
    window.startComparison();
    EXPECT_TRUE(window.comparisonRunning());
    // The GUI keeps running while the engine works: its steps appear in the jobs panel.
    ASSERT_TRUE(
        WaitFor([&] { return window.jobs()->jobCount() > jobs_before || finished; }, 20000));
    if (attempt == 0) {
      // A step's progress shows in its row while it runs (a pair's registration reports its
      // pyramid levels).
      const auto moving = [&] {
        for (const engine::TaskStatus& s : window.tasks()->statuses()) {
          const JobRow* row = window.jobs()->job(s.id);
          if (row != nullptr && row->state == JobRow::State::kRunning && row->progress > 0 &&
              row->progress < 1)
            return true;
        }
        return false;
      };
      EXPECT_TRUE(WaitFor(moving, 20000)) << "no running step with progress in the jobs panel";
    }
    window.cancelComparison();
    ASSERT_TRUE(WaitFor([&] { return finished; }, 20000)) << "attempt " << attempt;
    EXPECT_TRUE(cancelled) << error.toStdString();
    EXPECT_FALSE(window.comparisonRunning());
  }
}

TEST(Shortcuts, ConfigurableSavedAndFreeOfBareDigits) {
  QStandardPaths::setTestModeEnabled(true);
  testing::App();
  QSettings().remove("shortcuts");
  {
    MainWindow window;
    QAction* next = nullptr;
    for (QAction* action : window.shortcutActions()) {
      // AZERTY needs Shift for digits: no default may be a bare digit.
      const QKeySequence key = DefaultShortcut(action);
      for (int i = 0; i < key.count(); ++i) {
        const int k = key[i].key();
        EXPECT_FALSE(k >= Qt::Key_0 && k <= Qt::Key_9 &&
                     key[i].keyboardModifiers() == Qt::NoModifier)
            << action->objectName().toStdString();
      }
      if (action->objectName() == "next_pair") next = action;
    }
    ASSERT_NE(next, nullptr);
    EXPECT_EQ(next->shortcut(), QKeySequence(Qt::Key_PageDown));
    // What the shortcuts dialog's OK does. (The dialog itself is left out: a ShortcutsDialog
    // built in this binary makes it crash at exit, in Qt's post routines; not understood yet.)
    QList<QKeySequence> keys;
    for (QAction* action : window.shortcutActions())
      keys << (action == next ? QKeySequence(Qt::CTRL | Qt::Key_N) : action->shortcut());
    SaveShortcuts(window.shortcutActions(), keys);
    EXPECT_EQ(next->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_N));
    EXPECT_TRUE(ShortcutsHelp(window.shortcutActions()).contains("Ctrl+N"));
  }
  MainWindow again;  // a new session reads the saved choice
  for (QAction* action : again.shortcutActions()) {
    if (action->objectName() == "next_pair") {
      EXPECT_EQ(action->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_N));
    }
  }
  QSettings().remove("shortcuts");
}

}  // namespace
}  // namespace rivage
