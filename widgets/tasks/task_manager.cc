#include "widgets/tasks/task_manager.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage {

TaskManager::TaskManager(QObject* parent, int threads) : QObject(parent) {
  engine::EngineOptions options;
  options.threads = threads;
  engine_ = std::make_unique<engine::Engine>(options);
  // Worker threads: the status crosses to the GUI thread as a queued call (dropped if this
  // object is gone by then).
  engine_->AddObserver([this](const engine::TaskStatus& status) {
    QMetaObject::invokeMethod(
        this, [this, status] { onStatus(status); }, Qt::QueuedConnection);
  });
}

TaskManager::~TaskManager() {
  engine_->CancelAll();
  engine_.reset();  // waits for the workers; their last statuses are never delivered
}

engine::task_t TaskManager::addTask(std::unique_ptr<Task> task,
                                    const std::vector<engine::task_t>& dependencies) {
  Task* t = task.get();
  engine::TaskSpec spec;
  spec.name = task->description().toStdString();
  spec.dependencies = dependencies;
  spec.run = [t](Feedback& feedback) {
    t->run(feedback);
    // A task that returns after a cancel did not finish its work.
    if (feedback.IsCancelled()) throw Cancelled();
  };
  // The entry exists before any status arrives, so activeCount() counts the task at once. It
  // starts as queued whatever the engine's state is by now: finished() must come from the
  // final status's delivery, never from here.
  const engine::task_t id = engine_->Add(std::move(spec));
  Entry& entry = entries_[id];
  entry.status.id = id;
  entry.status.name = t->description().toStdString();
  entry.task = std::move(task);
  emit activeCountChanged(activeCount());
  emit progressChanged(t->description(), 0.0);
  return id;
}

int TaskManager::activeCount() const {
  int n = 0;
  for (const auto& [id, entry] : entries_) n += entry.status.finished() ? 0 : 1;
  return n;
}

std::vector<engine::TaskStatus> TaskManager::statuses() const {
  std::vector<engine::TaskStatus> out;
  for (const auto& [id, entry] : entries_) out.push_back(entry.status);
  return out;
}

const engine::TaskStatus* TaskManager::status(engine::task_t id) const {
  const auto it = entries_.find(id);
  return it == entries_.end() ? nullptr : &it->second.status;
}

void TaskManager::onStatus(const engine::TaskStatus& status) {
  Entry& entry = entries_[status.id];
  // Statuses are posted from several threads: the "queued" one (from Add's thread) may land
  // after "running", and nothing after the final one matters.
  if (entry.status.finished()) return;
  if (status.state == engine::TaskState::kQueued &&
      entry.status.state != engine::TaskState::kQueued)
    return;
  entry.status = status;
  emit taskStatusChanged(status.id);
  const QString description = QString::fromStdString(status.name);
  if (!status.finished()) {
    double sum = 0.0;
    int active = 0;
    for (const auto& [id, e] : entries_) {
      if (e.status.finished()) continue;
      sum += e.status.progress;
      ++active;
    }
    emit progressChanged(description, active == 0 ? 1.0 : sum / active);
    return;
  }
  const bool ok = status.state == engine::TaskState::kDone;
  const bool cancelled = status.state == engine::TaskState::kCancelled;
  const QString error = ok ? QString() : QString::fromStdString(status.error);
  if (entry.task) {
    std::unique_ptr<Task> task = std::move(entry.task);
    task->finished(ok, cancelled, error);
  }
  emit taskFinished(description, ok, cancelled ? tr("cancelled") : error);
  emit activeCountChanged(activeCount());
}

void TaskManager::cancel(qint64 id) { engine_->Cancel(id); }

void TaskManager::cancelAll() { engine_->CancelAll(); }

bool TaskManager::waitForIdle(int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (activeCount() > 0) {
    if (timer.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return true;
}

}  // namespace rivage
