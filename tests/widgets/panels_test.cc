// The workstation's panels: cost matrix, quality plot and export, project timeline, jobs.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QApplication>
#include <QFile>
#include <QMouseEvent>
#include <QProgressBar>
#include <QToolButton>
#include <QTreeWidget>

#include "tests/support/qt_app.h"
#include "tests/support/temp_dir.h"
#include "widgets/plots/cost_matrix_view.h"
#include "widgets/plots/plot_export.h"
#include "widgets/plots/quality_plot.h"
#include "widgets/tasks/jobs_panel.h"
#include "widgets/timeline/project_timeline.h"

namespace rivage {
namespace {

void Click(QWidget& w, QPointF at, Qt::MouseButton button = Qt::LeftButton,
           Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent press(QEvent::MouseButtonPress, at, w.mapToGlobal(at), button, button, modifiers);
  QApplication::sendEvent(&w, &press);
  QMouseEvent release(QEvent::MouseButtonRelease, at, w.mapToGlobal(at), button, Qt::NoButton,
                      modifiers);
  QApplication::sendEvent(&w, &release);
}

TEST(CostMatrixView, ClickingACellAsksForThatFramePair) {
  testing::App();
  CostMatrix m;
  m.a_frames = 20;
  m.b_frames = 10;
  for (int a = 0; a < 20; ++a)
    for (int b = 0; b < 10; ++b) m.cost.push_back(std::abs(a / 2.0f - b));
  for (int a = 0; a < 20; ++a) m.path.emplace_back(a, a / 2);
  CostMatrixView view;
  view.resize(600, 400);
  view.setMatrix(m, "140106", "140314");
  view.show();
  view.plot()->replot();
  int clicked_a = -1, clicked_b = -1;
  QObject::connect(&view, &CostMatrixView::cellClicked, [&](int a, int b) {
    clicked_a = a;
    clicked_b = b;
  });
  QCustomPlot* plot = view.plot();
  const QPointF cell(plot->xAxis->coordToPixel(13), plot->yAxis->coordToPixel(4));
  Click(*plot, cell);
  EXPECT_EQ(clicked_a, 13);
  EXPECT_EQ(clicked_b, 4);
  EXPECT_EQ(view.cellAt(QPoint(2, 2)), std::make_pair(-1, -1));  // outside the axes
  EXPECT_TRUE(plot->xAxis->label().contains("140106"));
}

TEST(QualityPlot, SharesAgainstWeeksAndExportsPngSvgPdf) {
  testing::App();
  QualityPlot plot;
  plot.resize(500, 350);
  plot.setComparisons({{"a", 10, 1, 1, 2}, {"b", 2, 8, 2, 0}, {"empty", 5, 0, 0, 0}});
  EXPECT_EQ(plot.pointCount(), 2);  // the comparison with no pair has no share
  auto precise = plot.plot()->graph(0)->data();
  EXPECT_DOUBLE_EQ(precise->at(0)->key, 2);  // sorted by weeks
  EXPECT_DOUBLE_EQ(precise->at(0)->value, 80);
  EXPECT_DOUBLE_EQ(plot.plot()->graph(2)->data()->at(1)->value, 50);

  testing::TempDir dir;
  const std::pair<const char*, QByteArray> formats[] = {{"q.png", QByteArray("\x89PNG")},
                                                        {"q.svg", QByteArray("<?xml")},
                                                        {"q.pdf", QByteArray("%PDF")}};
  for (const auto& [name, magic] : formats) {
    const QString path = QString::fromStdString(dir / name);
    EXPECT_EQ(ExportPlot(plot.plot(), path), QString()) << name;
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly)) << name;
    EXPECT_TRUE(file.read(magic.size()) == magic) << name;
    EXPECT_FALSE(QFile::exists(path + ".part"));
  }
  EXPECT_TRUE(ExportPlot(plot.plot(), QString::fromStdString(dir / "q.bmp")).contains("'bmp'"));
  EXPECT_TRUE(ExportPlot(plot.plot(), "/nonexistent/q.png").contains("/nonexistent/q.png"));
}

TEST(ProjectTimeline, PicksReferenceAndTargetByMouseAndKeyboard) {
  testing::App();
  ProjectTimeline timeline;
  timeline.resize(700, 150);
  timeline.setSurveys({{"140106", QDate(2014, 1, 6)},
                       {"140314", QDate(2014, 3, 14)},
                       {"140609", QDate(2014, 6, 9)}});
  timeline.setComparisons({{1, 0, 1, 5, 3, 2, false}});
  timeline.show();
  // Dates are spaced in proportion: 67 days, then 87.
  const double x0 = timeline.surveyPoint(0).x(), x1 = timeline.surveyPoint(1).x(),
               x2 = timeline.surveyPoint(2).x();
  EXPECT_NEAR((x2 - x1) / (x1 - x0), 87.0 / 67.0, 1e-9);
  int reference = -1, target = -1;
  QObject::connect(&timeline, &ProjectTimeline::referenceChanged, [&](int s) { reference = s; });
  QObject::connect(&timeline, &ProjectTimeline::targetChanged, [&](int s) { target = s; });
  Click(timeline, timeline.surveyPoint(1));
  EXPECT_EQ(reference, 1);
  Click(timeline, timeline.surveyPoint(2), Qt::LeftButton, Qt::ShiftModifier);
  EXPECT_EQ(target, 2);
  Click(timeline, timeline.surveyPoint(0), Qt::RightButton);
  EXPECT_EQ(target, 0);
  EXPECT_EQ(timeline.reference(), 1);
  // Keyboard: the focus is on survey 0 now; Right, R picks survey 1... Right again, T picks 2.
  QKeyEvent right(QEvent::KeyPress, Qt::Key_Right, Qt::NoModifier);
  QKeyEvent t(QEvent::KeyPress, Qt::Key_T, Qt::NoModifier);
  QApplication::sendEvent(&timeline, &right);
  QApplication::sendEvent(&timeline, &right);
  QApplication::sendEvent(&timeline, &t);
  EXPECT_EQ(target, 2);
  EXPECT_EQ(timeline.surveyAt(QPointF(1, 1)), -1);
}

TEST(JobsPanel, ShowsProgressAndErrorsAndCancelsOneTask) {
  testing::App();
  JobsPanel panel;
  JobRow job;
  job.id = 7;
  job.name = "register pair 3";
  job.state = JobRow::State::kRunning;
  job.progress = 0.25;
  job.elapsed_s = 10;
  job.eta_s = 30;
  panel.setJob(job);
  JobRow other = job;
  other.id = 8;
  other.state = JobRow::State::kFailed;
  other.error = "flow.flo: truncated";
  panel.setJob(other);
  ASSERT_EQ(panel.jobCount(), 2);
  QTreeWidgetItem* item = panel.tree()->topLevelItem(0);
  EXPECT_EQ(item->text(JobsPanel::kTime), "10 s / 30 s");
  QWidget* cell = panel.tree()->itemWidget(item, JobsPanel::kProgress);
  EXPECT_EQ(cell->findChild<QProgressBar*>()->value(), 250);
  EXPECT_EQ(panel.tree()->topLevelItem(1)->text(JobsPanel::kError), "flow.flo: truncated");

  qint64 cancelled = 0;
  QObject::connect(&panel, &JobsPanel::cancelRequested, [&](qint64 id) { cancelled = id; });
  cell->findChild<QToolButton*>()->click();
  EXPECT_EQ(cancelled, 7);
  EXPECT_FALSE(panel.tree()
                   ->itemWidget(panel.tree()->topLevelItem(1), JobsPanel::kProgress)
                   ->findChild<QToolButton*>()
                   ->isEnabled());
  panel.clearFinished();
  EXPECT_EQ(panel.jobCount(), 1);
  EXPECT_EQ(FormatDuration(200), "3 min 20 s");
  EXPECT_EQ(FormatDuration(-1), "—");
}

}  // namespace
}  // namespace rivage
