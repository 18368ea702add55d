// Starting a comparison of the picked surveys from the window: the engine runs it in the
// background (the GUI never blocks), the jobs panel shows each task, and the viewers show the
// pairs once stored.
#include <QMessageBox>
#include <QPointer>
#include <QStatusBar>
#include <QThreadPool>
#include <condition_variable>
#include <mutex>

#include "app/gui/compare_job.h"
#include "app/gui/comparison_controller.h"
#include "app/gui/label_controller.h"
#include "app/gui/main_window.h"
#include "core/engine/engine.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "widgets/common/survey_model.h"
#include "widgets/tasks/jobs_panel.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/timeline/project_timeline.h"

namespace rivage {
namespace {

JobRow RowOf(const engine::TaskStatus& s) {
  JobRow row;
  row.id = s.id;
  row.name = QString::fromStdString(s.name);
  switch (s.state) {
    case engine::TaskState::kQueued:
      row.state = JobRow::State::kQueued;
      break;
    case engine::TaskState::kRunning:
      row.state = JobRow::State::kRunning;
      break;
    case engine::TaskState::kDone:
      row.state = JobRow::State::kDone;
      break;
    case engine::TaskState::kFailed:
      row.state = JobRow::State::kFailed;
      break;
    case engine::TaskState::kCancelled:
      row.state = JobRow::State::kCancelled;
      break;
  }
  row.progress = s.finished() && s.state == engine::TaskState::kDone ? 1.0 : s.progress;
  row.elapsed_s = s.elapsed_s;
  row.eta_s = s.eta_s;
  row.error = QString::fromStdString(s.error);
  return row;
}

}  // namespace

struct MainWindow::CompareRun {
  Feedback feedback;
  QString a;
  QString b;
  bool running = false;  // GUI thread only
  // Set by the comparison's thread as its last act: the window must not destroy the engine
  // the thread uses before then (a window closed mid-comparison freed it under the thread).
  std::mutex mutex;
  std::condition_variable ended;
  bool thread_done = false;
};

void MainWindow::stopComparison() {
  if (!run_) return;
  run_->feedback.Cancel();
  std::unique_lock<std::mutex> lock(run_->mutex);
  run_->ended.wait(lock, [&] { return run_->thread_done; });
}

void MainWindow::showJob(qint64 id) {
  if (const engine::TaskStatus* status = tasks_->status(id)) jobs_->setJob(RowOf(*status));
}

void MainWindow::startComparison() {
  const int ra = project_timeline_->reference(), rb = project_timeline_->target();
  if (comparisons_->project() == nullptr || ra < 0 || rb < 0 || ra == rb) {
    statusBar()->showMessage(
        tr("Pick a reference and a different target on the timeline of a project first"));
    return;
  }
  if (run_ && run_->running) {
    statusBar()->showMessage(tr("A comparison is already running (cancel it in Jobs)"));
    return;
  }
  run_ = std::make_shared<CompareRun>();
  run_->a = QString::fromStdString(model_->survey(ra).id);
  run_->b = QString::fromStdString(model_->survey(rb).id);
  run_->running = true;
  const std::string project_path = comparisons_->project()->path();
  std::shared_ptr<project::Project> writer = labels_->sharedProject();
  std::shared_ptr<CompareRun> run = run_;
  engine::Engine* engine = &tasks_->engine();
  QPointer<MainWindow> self(this);
  showPanel(QStringLiteral("jobs"));
  statusBar()->showMessage(tr("Comparing %1 onto %2…").arg(run->b, run->a));
  // CompareSurveys waits for the tasks it adds to the window's engine (each shown in the jobs
  // panel), so it runs on a thread of its own, not as an engine task.
  QThreadPool::globalInstance()->start([self, run, engine, project_path, writer] {
    QString error;
    bool cancelled = false;
    try {
      RunComparison(writer.get(), project_path, *engine, run->a.toStdString(), run->b.toStdString(),
                    &run->feedback);
    } catch (const Cancelled&) {
      cancelled = true;
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(self, [self, run, error, cancelled] {
      run->running = false;
      if (!self) return;
      self->comparisons_->reload();
      self->statusBar()->showMessage(
          cancelled         ? tr("Comparison of %1 onto %2 cancelled").arg(run->b, run->a)
          : error.isEmpty() ? tr("Comparison of %1 onto %2 done").arg(run->b, run->a)
                            : tr("Comparison of %1 onto %2 failed: %3").arg(run->b, run->a, error));
      if (error.isEmpty() && !cancelled) self->comparisons_->showComparison(run->a, run->b, 0);
      emit self->comparisonFinished(error.isEmpty() && !cancelled, cancelled, error);
    });
    std::lock_guard<std::mutex> lock(run->mutex);
    run->thread_done = true;
    run->ended.notify_all();
  });
}

void MainWindow::cancelComparison() {
  if (run_ && run_->running) run_->feedback.Cancel();
}

bool MainWindow::comparisonRunning() const { return run_ && run_->running; }

}  // namespace rivage
