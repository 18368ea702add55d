// Opening a project file or survey folders, in the background.
#include <QFileInfo>
#include <QListWidget>
#include <QStatusBar>
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "app/gui/comparison_controller.h"
#include "app/gui/cost_matrix_folder.h"
#include "app/gui/label_controller.h"
#include "app/gui/main_window.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/survey/survey_loader.h"
#include "core/survey/survey_set.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/file.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/plots/cost_matrix_view.h"
#include "widgets/tasks/task_manager.h"

namespace rivage {
namespace {

// Imports the surveys (of a project, or of a folder) on a worker thread; the GUI thread then
// hands them to the model.
class OpenTask : public Task {
 public:
  using Done = std::function<void(bool ok, const QString& error, SurveySet set,
                                  std::vector<std::unique_ptr<slam::SlamMap>> slam,
                                  QStringList problems, std::shared_ptr<project::Project> project,
                                  std::shared_ptr<project::Project> writer)>;
  OpenTask(QString path, Done done) : path_(std::move(path)), done_(std::move(done)) {}
  QString description() const override { return MainWindow::tr("Opening %1").arg(path_); }
  void run(Feedback& feedback) override {
    feedback.SetProgress(0.0);
    if (QFileInfo(path_).isFile())
      LoadProject(feedback);
    else
      set_ = LoadSurveySet(path_.toStdString());
    // SLAM results saved beside each survey (<survey>/slam/), shown on the map and plots.
    for (size_t i = 0; i < set_.surveys.size(); ++i) {
      feedback.ThrowIfCancelled();
      feedback.SetProgress(0.5 + 0.5 * i / set_.surveys.size());
      const std::string dir = slam::SlamDirOf(set_.surveys[i].root);
      std::unique_ptr<slam::SlamMap> slam;
      if (slam::HasSlamMap(dir)) {
        try {
          slam = std::make_unique<slam::SlamMap>(slam::ReadSlamMap(dir));
        } catch (const Error& e) {
          problems_ << QString::fromUtf8(e.what());
        }
      }
      slam_.push_back(std::move(slam));
    }
    feedback.SetProgress(1.0);
  }
  void finished(bool ok, bool, const QString& error) override {
    done_(ok, error, std::move(set_), std::move(slam_), problems_, std::move(project_),
          std::move(writer_));
  }

 private:
  // The project's surveys, in its order (by date, then id), read where they were imported
  // from. The window is the project's one writer, for the labels (read-only, with the reason
  // in its notice, when another process writes); the viewers read through a connection of
  // their own, which never waits for a write.
  void LoadProject(Feedback& feedback) {
    writer_ = std::make_shared<project::Project>(
        project::Project::Open(path_.toStdString(), project::OpenMode::kReadWriteOrReadOnly));
    if (!writer_->read_only()) labels::LabelStore migrate(writer_.get());  // the labels' tables
    project_ = std::make_shared<project::Project>(
        project::Project::Open(path_.toStdString(), project::OpenMode::kReadOnly));
    const std::vector<project::SurveyRecord> records = project_->Surveys();
    // One survey per worker at a time: 33 surveys of 4,000 frames import in parallel.
    const size_t n = records.size();
    std::vector<std::optional<Survey>> surveys(n);
    std::vector<ImportReport> reports(n);
    std::vector<std::string> errors(n);
    std::atomic<size_t> next{0}, done{0};
    const auto work = [&] {
      for (size_t i; (i = next++) < n && !feedback.IsCancelled();) {
        try {
          surveys[i] = LoadSurvey(records[i].root, &reports[i]);
        } catch (const Error& e) {
          errors[i] = e.what();
        }
        feedback.SetProgress(0.5 * (++done) / n);
      }
    };
    std::vector<std::thread> threads;
    const size_t count = std::min<size_t>(n, std::max(1u, std::thread::hardware_concurrency()));
    for (size_t t = 1; t < count; ++t) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    feedback.ThrowIfCancelled();
    for (size_t i = 0; i < n; ++i) {
      if (surveys[i]) {
        set_.surveys.push_back(std::move(*surveys[i]));
        set_.reports.push_back(std::move(reports[i]));
      } else {
        // Reported, not dropped silently; the other surveys open.
        set_.failures.push_back(errors[i]);
      }
    }
  }

  QString path_;
  Done done_;
  SurveySet set_;
  std::vector<std::unique_ptr<slam::SlamMap>> slam_;
  QStringList problems_;
  std::shared_ptr<project::Project> project_;
  std::shared_ptr<project::Project> writer_;
};

// Reads an alignment's matrix.csv and path.csv (core/align) on a worker thread.
class OpenMatrixTask : public Task {
 public:
  using Done = std::function<void(bool ok, const QString& error, const CostMatrix& matrix,
                                  std::vector<seq_t> a_seqs, std::vector<seq_t> b_seqs)>;
  OpenMatrixTask(QString dir, Done done) : dir_(std::move(dir)), done_(std::move(done)) {}
  QString description() const override {
    return MainWindow::tr("Reading the cost matrix %1").arg(dir_);
  }
  void run(Feedback& feedback) override {
    CostMatrixFolder read = ReadCostMatrixFolder(dir_.toStdString());
    feedback.SetProgress(1.0);
    matrix_ = std::move(read.matrix);
    a_seqs_ = std::move(read.a_seqs);
    b_seqs_ = std::move(read.b_seqs);
  }
  void finished(bool ok, bool, const QString& error) override {
    done_(ok, error, matrix_, std::move(a_seqs_), std::move(b_seqs_));
  }

 private:
  QString dir_;
  Done done_;
  CostMatrix matrix_;
  std::vector<seq_t> a_seqs_;
  std::vector<seq_t> b_seqs_;
};

}  // namespace

void MainWindow::openCostMatrix(const QString& dir) {
  tasks_->addTask(std::make_unique<OpenMatrixTask>(
      dir, [this, dir](bool ok, const QString& error, const CostMatrix& matrix,
                       std::vector<seq_t> a_seqs, std::vector<seq_t> b_seqs) {
        if (ok) {
          const project::ComparisonRecord* c = comparisons_->current();
          comparisons_->setCostMatrix(matrix, std::move(a_seqs), std::move(b_seqs),
                                      c ? QString::fromStdString(c->a) : tr("A"),
                                      c ? QString::fromStdString(c->b) : tr("B"));
          showPanel(QStringLiteral("matrix"));
          statusBar()->showMessage(tr("Cost matrix of %1").arg(dir));
        } else {
          problems_->addItem(error);
          statusBar()->showMessage(tr("Cannot read the cost matrix of %1").arg(dir));
        }
        emit costMatrixOpened(ok, error);
      }));
}

void MainWindow::openPath(const QString& path) {
  problems_->clear();
  statusBar()->showMessage(tr("Opening %1…").arg(path));
  tasks_->addTask(std::make_unique<OpenTask>(
      path, [this, path](bool ok, const QString& error, SurveySet set,
                         std::vector<std::unique_ptr<slam::SlamMap>> slam, QStringList problems,
                         std::shared_ptr<project::Project> project,
                         std::shared_ptr<project::Project> writer) {
        if (ok)
          showOpened(path, std::move(set), std::move(slam), problems, std::move(project),
                     std::move(writer));
        else
          showOpenFailure(path, error);
      }));
}

void MainWindow::showOpened(const QString& path, SurveySet set,
                            std::vector<std::unique_ptr<slam::SlamMap>> slam,
                            const QStringList& slam_problems,
                            std::shared_ptr<project::Project> project,
                            std::shared_ptr<project::Project> writer) {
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
  // A SLAM result that cannot be read is an error of the opening, counted as one.
  for (const QString& problem : slam_problems) problems_->addItem(problem);
  errors += static_cast<int>(slam_problems.size());
  const int count = static_cast<int>(set.surveys.size());
  model_->setSurveys(std::move(set), path, std::move(slam));
  comparisons_->setProject(std::move(project));
  const QString read_only =
      writer && writer->read_only()
          ? QStringLiteral(" — ") +
                tr("read-only, labels disabled: %1").arg(QString::fromStdString(writer->notice()))
          : QString();
  labels_->setProject(std::move(writer));
  cursor_->setCurrent(0, 0);
  // Survey folders (or a project without comparisons) have nothing to flicker: show the frames.
  if (comparisons_->current() == nullptr) showPanel(QStringLiteral("frame"));
  rememberRecent(path);
  statusBar()->showMessage(tr("%1: %n survey(s)", nullptr, count).arg(path) + QStringLiteral(", ") +
                           tr("%n frame(s)", nullptr, frames) + QStringLiteral(", ") +
                           tr("%n error(s)", nullptr, errors) + QStringLiteral(", ") +
                           tr("%n warning(s)", nullptr, warnings) + read_only);
  emit surveysOpened(true);
}

void MainWindow::showOpenFailure(const QString& path, const QString& error) {
  problems_->addItem(error);
  statusBar()->showMessage(tr("Cannot open %1").arg(path));
  emit surveysOpened(false);
}

}  // namespace rivage
