#include "app/gui/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QKeyEvent>
#include <QListWidget>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include "app/gui/comparison_controller.h"
#include "app/gui/label_controller.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/plots/cost_matrix_view.h"
#include "widgets/plots/plot_export.h"
#include "widgets/plots/quality_plot.h"
#include "widgets/plots/slam_plot.h"
#include "widgets/plots/survey_plot.h"
#include "widgets/tasks/jobs_panel.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/tasks/task_progress_widget.h"
#include "widgets/timeline/project_timeline.h"
#include "widgets/timeline/survey_timeline.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/frame_view.h"
#include "widgets/viewers/side_by_side_view.h"
#include "widgets/viewers/view_link.h"

// The icons are compiled into this static library: their registration must be pulled in by
// hand, at global scope (Q_INIT_RESOURCE cannot be used inside a namespace).
static void InitIconResources() { Q_INIT_RESOURCE(icons); }

namespace rivage {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      model_(new SurveyModel(this)),
      tasks_(new TaskManager(this)),
      cursor_(new TimeCursor(this)),
      link_(new ViewLink(this)) {
  InitIconResources();
  setWindowTitle(tr("Rivage — lakeshore survey inspection"));
  setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
  map_ = new TrajectoryMapView(model_, cursor_);
  setCentralWidget(map_);
  frame_view_ = new FrameView(model_, cursor_);
  plot_ = new SurveyPlot(model_, cursor_);
  slam_plot_ = new SlamPlot(model_, cursor_);
  quality_ = new QualityPlot;
  timeline_ = new SurveyTimeline(model_, cursor_);
  project_timeline_ = new ProjectTimeline;
  flicker_ = new FlickerPanel(link_);
  side_ = new SideBySideView;
  side_->addTo(link_);
  matrix_ = new CostMatrixView;
  jobs_ = new JobsPanel;
  problems_ = new QListWidget;

  plots_ = new QTabWidget;
  plots_->addTab(slam_plot_, tr("SLAM reprojection"));
  plots_->addTab(quality_, tr("Quality vs weeks apart"));
  plots_->addTab(plot_, tr("Heading"));
  plot_->setMinimumHeight(200);
  // Every plot exports as PNG, SVG or PDF from its context menu.
  for (QCustomPlot* p : {slam_plot_->surveysPlot(), slam_plot_->framesPlot(), plot_->plot()})
    AddExportMenu(p);
  auto* timeline_box = new QWidget;
  auto* timeline_layout = new QVBoxLayout(timeline_box);
  timeline_layout->setContentsMargins(2, 2, 2, 2);
  timeline_layout->addWidget(project_timeline_, 1);
  timeline_layout->addWidget(timeline_);

  QDockWidget* flicker =
      addPanel(QStringLiteral("flicker"), tr("Flicker"), flicker_, Qt::RightDockWidgetArea);
  QDockWidget* side =
      addPanel(QStringLiteral("side"), tr("Side by side"), side_, Qt::RightDockWidgetArea);
  QDockWidget* matrix =
      addPanel(QStringLiteral("matrix"), tr("Cost matrix"), matrix_, Qt::RightDockWidgetArea);
  QDockWidget* frame =
      addPanel(QStringLiteral("frame"), tr("Frame"), frame_view_, Qt::RightDockWidgetArea);
  tabifyDockWidget(flicker, side);
  tabifyDockWidget(flicker, matrix);
  tabifyDockWidget(flicker, frame);
  flicker->raise();
  QDockWidget* timeline =
      addPanel(QStringLiteral("timeline"), tr("Timeline"), timeline_box, Qt::BottomDockWidgetArea);
  QDockWidget* plots =
      addPanel(QStringLiteral("plots"), tr("Plots"), plots_, Qt::BottomDockWidgetArea);
  QDockWidget* jobs = addPanel(QStringLiteral("jobs"), tr("Jobs"), jobs_, Qt::BottomDockWidgetArea);
  QDockWidget* problems = addPanel(QStringLiteral("problems"), tr("Import problems"), problems_,
                                   Qt::BottomDockWidgetArea);
  splitDockWidget(timeline, plots, Qt::Horizontal);
  tabifyDockWidget(plots, jobs);
  tabifyDockWidget(plots, problems);
  plots->raise();
  resizeDocks({flicker}, {620}, Qt::Horizontal);
  resizeDocks({timeline, plots}, {230, 230}, Qt::Vertical);

  comparisons_ = new ComparisonController(
      model_, cursor_, {flicker_, side_, matrix_, project_timeline_, quality_, map_}, this);
  labels_ = new LabelController(cursor_, comparisons_, {flicker_, side_, map_, tasks_}, this);
  QDockWidget* labels =
      addPanel(QStringLiteral("labels"), tr("Labels"), labels_->widget(), Qt::RightDockWidgetArea);
  splitDockWidget(flicker, labels, Qt::Vertical);
  connect(model_, &SurveyModel::surveysChanged, this, [this] {
    comparisons_->setProject(nullptr);
    labels_->setProject(nullptr);
  });
  connect(comparisons_, &ComparisonController::matrixError, problems_,
          [this](const QString& error) { problems_->addItem(error); });
  // The jobs panel lists every task of the window's engine: opening, comparisons' steps.
  connect(jobs_, &JobsPanel::cancelRequested, tasks_, &TaskManager::cancel);
  connect(tasks_, &TaskManager::taskStatusChanged, this, &MainWindow::showJob);
  buildMenus();
  statusBar()->addPermanentWidget(new TaskProgressWidget(tasks_));
  statusBar()->showMessage(tr("Open a project or a survey folder (File menu)"));
  resize(1400, 900);
  default_layout_ = saveState();
  // The layout of the last session (kept across projects: opening one does not touch it).
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

// A running comparison uses the task manager's engine from its own thread: it stops before the
// members go.
MainWindow::~MainWindow() { stopComparison(); }

QDockWidget* MainWindow::addPanel(const QString& name, const QString& title, QWidget* widget,
                                  Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);  // saveState() keys the layout by it
  dock->setWidget(widget);
  addDockWidget(area, dock);
  panels_.emplace_back(name, dock);
  return dock;
}

QStringList MainWindow::panelNames() {
  return {QStringLiteral("map"),   QStringLiteral("timeline"), QStringLiteral("flicker"),
          QStringLiteral("side"),  QStringLiteral("matrix"),   QStringLiteral("jobs"),
          QStringLiteral("plots"), QStringLiteral("labels")};
}

bool MainWindow::showPanel(const QString& name) {
  if (name == QLatin1String("map")) {
    map_->setFocus();
    return true;
  }
  for (const auto& [panel, dock] : panels_) {
    if (panel != name) continue;
    dock->show();
    dock->raise();
    if (name == QLatin1String("plots")) plots_->setCurrentWidget(slam_plot_);
    dock->widget()->setFocus();
    return true;
  }
  return false;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
  const int s = cursor_->survey(), f = cursor_->frame();
  const int frames =
      s >= 0 && s < model_->count() ? static_cast<int>(model_->survey(s).frames.size()) : 0;
  if (event->key() == Qt::Key_Right || event->key() == Qt::Key_Period) {
    if (f + 1 < frames) cursor_->setFrame(f + 1);
  } else if (event->key() == Qt::Key_Left || event->key() == Qt::Key_Comma) {
    if (f > 0 && frames > 0) cursor_->setFrame(f - 1);
  } else {
    QMainWindow::keyPressEvent(event);
  }
}

}  // namespace rivage
