#pragma once

#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <vector>

#include "core/engine/engine.h"

namespace rivage {

class Feedback;

// A unit of background work in the QgsTask spirit: run() executes on a worker thread with a
// Feedback for progress and cancellation; finished() is then called on the GUI thread with
// the outcome, so it may touch widgets (and create QPixmaps) safely.
class Task {
 public:
  virtual ~Task() = default;
  virtual QString description() const = 0;
  // Worker thread. Throw rivage::Error (or any std::exception) to fail with its message;
  // rivage::Cancelled when Feedback says so.
  virtual void run(Feedback& feedback) = 0;
  // GUI thread. `error` is empty on success; `cancelled` is true when the user stopped it.
  virtual void finished(bool ok, bool cancelled, const QString& error) = 0;
};

// The window's view of the task engine (core/engine): Tasks and plain engine tasks run on the
// engine's worker pool; their statuses reach the GUI thread as signals. One manager per window;
// the TaskProgressWidget shows what it is doing and offers Cancel, the jobs panel lists
// statuses().
class TaskManager : public QObject {
  Q_OBJECT

 public:
  // threads: the engine's worker threads (0: one per core).
  explicit TaskManager(QObject* parent = nullptr, int threads = 0);
  ~TaskManager() override;  // cancels and waits for running tasks

  // Returns the task's id in the engine. `dependencies` are engine task ids.
  engine::task_t addTask(std::unique_ptr<Task> task,
                         const std::vector<engine::task_t>& dependencies = {});
  // The engine itself, for work that is not a Task (e.g. the tasks of a comparison, added by
  // core code): their statuses are followed like those of Tasks.
  engine::Engine& engine() { return *engine_; }

  // Tasks not finished yet (as last seen on the GUI thread).
  int activeCount() const;
  // The latest status of every task seen, by id (finished ones included), and of one task
  // (nullptr when unknown). GUI thread.
  std::vector<engine::TaskStatus> statuses() const;
  const engine::TaskStatus* status(engine::task_t id) const;
  // Blocks (processing events) until no task runs; for tests and screenshot mode.
  bool waitForIdle(int timeout_ms);

 public slots:
  void cancel(qint64 id);
  void cancelAll();

 signals:
  // Aggregated over the unfinished tasks: the latest description and mean progress.
  void progressChanged(const QString& description, double fraction);
  void activeCountChanged(int count);
  void taskFinished(const QString& description, bool ok, const QString& error);
  // Any change of the task's status (state, progress, message); status(id) has it.
  void taskStatusChanged(qint64 id);

 private:
  struct Entry {
    std::unique_ptr<Task> task;  // null for plain engine tasks; dropped once finished
    engine::TaskStatus status;
  };
  void onStatus(const engine::TaskStatus& status);

  std::map<engine::task_t, Entry> entries_;
  std::unique_ptr<engine::Engine> engine_;
};

}  // namespace rivage
