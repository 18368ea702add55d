#include "app/gui/main_window.h"

#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QKeyEvent>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include <functional>

#include "core/util/error.h"
#include "core/util/feedback.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/plots/slam_plot.h"
#include "widgets/plots/survey_plot.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/tasks/task_progress_widget.h"
#include "widgets/timeline/survey_timeline.h"
#include "widgets/viewers/frame_view.h"

namespace rivage {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      model_(new SurveyModel(this)),
      tasks_(new TaskManager(this)),
      cursor_(new TimeCursor(this)) {
  setWindowTitle(tr("Rivage — lakeshore survey inspection"));
  map_ = new TrajectoryMapView(model_, cursor_);
  frame_view_ = new FrameView(model_, cursor_);
  plot_ = new SurveyPlot(model_, cursor_);
  timeline_ = new SurveyTimeline(model_, cursor_);

  slam_plot_ = new SlamPlot(model_, cursor_);
  plots_ = new QTabWidget;
  plots_->addTab(plot_, tr("Heading"));
  plots_->addTab(slam_plot_, tr("SLAM"));
  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(frame_view_);
  right->addWidget(plots_);
  right->setSizes({330, 270});
  plot_->setMinimumHeight(220);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(map_);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);

  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split, 1);
  layout->addWidget(timeline_);
  setCentralWidget(central);

  problems_ = new QListWidget;
  auto* dock = new QDockWidget(tr("Import problems"), this);
  dock->setObjectName(QStringLiteral("problems"));
  dock->setWidget(problems_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  resizeDocks({dock}, {90}, Qt::Vertical);
  buildMenus();
  statusBar()->addPermanentWidget(new TaskProgressWidget(tasks_));
  statusBar()->showMessage(tr("Open a survey folder (File ▸ Open)"));
  resize(1280, 800);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open survey folder…"), this, &MainWindow::openDialog);
  open->setShortcut(QKeySequence::Open);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::quit);
  quit->setShortcut(QKeySequence::Quit);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Reset map view"), this, [this] { map_->resetView(); });
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Rivage"), this, [this] {
    QMessageBox::about(this, tr("About Rivage"),
                       tr("Rivage aligns and registers repeated lakeshore surveys so that a person "
                          "can inspect changes (method of Griffith & Pradalier)."));
  });
}

void MainWindow::openDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open survey folder"));
  if (!dir.isEmpty()) openPath(dir);
}

namespace {

// Imports the surveys on a worker thread; the GUI thread then hands them to the model.
class OpenSurveysTask : public Task {
 public:
  using Done =
      std::function<void(bool ok, const QString& error, SurveySet set,
                         std::vector<std::unique_ptr<SlamMap>> slam, QStringList problems)>;
  OpenSurveysTask(QString path, Done done) : path_(std::move(path)), done_(std::move(done)) {}
  QString description() const override { return MainWindow::tr("Opening %1").arg(path_); }
  void run(Feedback& feedback) override {
    feedback.SetProgress(0.0);
    set_ = LoadSurveySet(path_.toStdString());
    // SLAM results saved beside each survey (<survey>/slam/), shown on the map and plots.
    for (size_t i = 0; i < set_.surveys.size(); ++i) {
      feedback.ThrowIfCancelled();
      feedback.SetProgress(0.5 + 0.5 * i / set_.surveys.size());
      const std::string dir = SlamDirOf(set_.surveys[i].root);
      std::unique_ptr<SlamMap> slam;
      if (HasSlamMap(dir)) {
        try {
          slam = std::make_unique<SlamMap>(ReadSlamMap(dir));
        } catch (const Error& e) {
          problems_ << QString::fromUtf8(e.what());
        }
      }
      slam_.push_back(std::move(slam));
    }
    feedback.SetProgress(1.0);
  }
  void finished(bool ok, bool, const QString& error) override {
    done_(ok, error, std::move(set_), std::move(slam_), problems_);
  }

 private:
  QString path_;
  Done done_;
  SurveySet set_;
  std::vector<std::unique_ptr<SlamMap>> slam_;
  QStringList problems_;
};

}  // namespace

void MainWindow::openPath(const QString& path) {
  problems_->clear();
  statusBar()->showMessage(tr("Opening %1…").arg(path));
  tasks_->addTask(std::make_unique<OpenSurveysTask>(
      path, [this, path](bool ok, const QString& error, SurveySet set,
                         std::vector<std::unique_ptr<SlamMap>> slam, QStringList problems) {
        if (ok)
          showOpened(path, std::move(set), std::move(slam), problems);
        else
          showOpenFailure(path, error);
      }));
}

void MainWindow::showOpened(const QString& path, SurveySet set,
                            std::vector<std::unique_ptr<SlamMap>> slam,
                            const QStringList& slam_problems) {
  int frames = 0, errors = 0, warnings = 0;
  for (size_t i = 0; i < set.surveys.size(); ++i) {
    frames += static_cast<int>(set.surveys[i].frames.size());
    for (const Diagnostic& d : set.reports[i].diagnostics.errors()) {
      problems_->addItem(QString::fromStdString(d.ToString()));
      ++errors;
    }
    for (const Diagnostic& d : set.reports[i].diagnostics.warnings()) {
      problems_->addItem(QString::fromStdString(d.ToString()));
      ++warnings;
    }
  }
  for (const std::string& failure : set.failures)
    problems_->addItem(QString::fromStdString(failure));
  for (const QString& problem : slam_problems) problems_->addItem(problem);
  const int count = static_cast<int>(set.surveys.size());
  model_->setSurveys(std::move(set), path, std::move(slam));
  cursor_->setCurrent(0, 0);
  statusBar()->showMessage(tr("%1: %n survey(s)", nullptr, count).arg(path) + QStringLiteral(", ") +
                           tr("%n frame(s)", nullptr, frames) + QStringLiteral(", ") +
                           tr("%n error(s)", nullptr, errors) + QStringLiteral(", ") +
                           tr("%n warning(s)", nullptr, warnings));
  emit surveysOpened(true);
}

void MainWindow::showOpenFailure(const QString& path, const QString& error) {
  problems_->addItem(error);
  statusBar()->showMessage(tr("Cannot open %1").arg(path));
  emit surveysOpened(false);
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
