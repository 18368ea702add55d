#pragma once

#include <QHash>
#include <QString>
#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;

namespace rivage {

// One background task as the jobs panel shows it (the window fills it from the engine's
// task status; the panel itself runs nothing).
struct JobRow {
  qint64 id = 0;
  QString name;
  enum class State { kQueued, kRunning, kDone, kFailed, kCancelled } state = State::kQueued;
  double progress = 0.0;  // [0, 1]
  double elapsed_s = 0.0;
  double eta_s = -1.0;  // unknown when negative
  QString error;
  bool finished() const { return state != State::kQueued && state != State::kRunning; }
};

// Every task of the session (import, simulate, SLAM, alignment, view set, registration,
// export): state, progress, elapsed time and ETA, a Cancel button while it runs, and the error
// when it fails.
class JobsPanel : public QWidget {
  Q_OBJECT

 public:
  enum Column { kName, kState, kProgress, kTime, kError, kColumns };

  explicit JobsPanel(QWidget* parent = nullptr);
  // Adds the task or updates its row.
  void setJob(const JobRow& job);
  int jobCount() const { return static_cast<int>(rows_.size()); }
  const JobRow* job(qint64 id) const;
  QTreeWidget* tree() const { return tree_; }

 public slots:
  void clearFinished();

 signals:
  void cancelRequested(qint64 id);

 private:
  struct Row {
    JobRow job;
    QTreeWidgetItem* item = nullptr;
  };
  QTreeWidget* tree_;
  QHash<qint64, Row> rows_;
};

// "3 min 20 s", "45 s", "—" for unknown (negative).
QString FormatDuration(double seconds);

}  // namespace rivage
