#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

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

// Runs Tasks on a thread pool and reports their progress on the GUI thread. One manager per
// window; the TaskProgressWidget shows what it is doing and offers Cancel.
class TaskManager : public QObject {
  Q_OBJECT

 public:
  explicit TaskManager(QObject* parent = nullptr);
  ~TaskManager() override;  // cancels and waits for running tasks

  void addTask(std::unique_ptr<Task> task);
  int activeCount() const;
  // Blocks (processing events) until no task runs; for tests and screenshot mode.
  bool waitForIdle(int timeout_ms);

 public slots:
  void cancelAll();

 signals:
  // Aggregated over the running tasks: the latest description and mean progress.
  void progressChanged(const QString& description, double fraction);
  void activeCountChanged(int count);
  void taskFinished(const QString& description, bool ok, const QString& error);

 private:
  struct Running;
  void onProgress(Running* running, double fraction);
  void onDone(Running* running, bool ok, bool cancelled, const QString& error);

  std::vector<std::unique_ptr<Running>> running_;
};

}  // namespace rivage
