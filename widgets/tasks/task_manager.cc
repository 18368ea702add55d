#include "widgets/tasks/task_manager.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPointer>
#include <QThreadPool>
#include <atomic>

#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage {

struct TaskManager::Running {
  std::unique_ptr<Task> task;
  std::unique_ptr<Feedback> feedback;
  QString description;
  double progress = 0.0;
  std::atomic<bool> done{false};
  std::atomic<int> last_percent{-1};
};

TaskManager::TaskManager(QObject* parent) : QObject(parent) {}

TaskManager::~TaskManager() {
  cancelAll();
  for (auto& r : running_)
    while (!r->done.load()) QThreadPool::globalInstance()->waitForDone(50);
}

int TaskManager::activeCount() const { return static_cast<int>(running_.size()); }

void TaskManager::addTask(std::unique_ptr<Task> task) {
  auto running = std::make_unique<Running>();
  Running* r = running.get();
  r->description = task->description();
  r->task = std::move(task);
  QPointer<TaskManager> self(this);
  // Progress crosses to the GUI thread at most once per percent.
  r->feedback = std::make_unique<Feedback>([self, r](double fraction, const std::string&) {
    const int percent = static_cast<int>(fraction * 100.0);
    if (r->last_percent.exchange(percent) == percent) return;
    QMetaObject::invokeMethod(
        self,
        [self, r, fraction] {
          if (self) self->onProgress(r, fraction);
        },
        Qt::QueuedConnection);
  });
  running_.push_back(std::move(running));
  emit activeCountChanged(activeCount());
  emit progressChanged(r->description, 0.0);
  QThreadPool::globalInstance()->start([self, r] {
    bool ok = true, cancelled = false;
    QString error;
    try {
      r->task->run(*r->feedback);
      if (r->feedback->IsCancelled()) ok = false, cancelled = true;
    } catch (const Cancelled&) {
      ok = false;
      cancelled = true;
    } catch (const std::exception& e) {
      ok = false;
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(
        self,
        [self, r, ok, cancelled, error] {
          if (self) self->onDone(r, ok, cancelled, error);
        },
        Qt::QueuedConnection);
    r->done.store(true);
  });
}

void TaskManager::onProgress(Running* r, double fraction) {
  r->progress = fraction;
  double sum = 0.0;
  for (const auto& x : running_) sum += x->progress;
  emit progressChanged(r->description, running_.empty() ? 1.0 : sum / running_.size());
}

void TaskManager::onDone(Running* r, bool ok, bool cancelled, const QString& error) {
  r->task->finished(ok, cancelled, error);
  const QString description = r->description;
  for (auto it = running_.begin(); it != running_.end(); ++it) {
    if (it->get() != r) continue;
    while (!r->done.load()) QThreadPool::globalInstance()->waitForDone(5);
    running_.erase(it);
    break;
  }
  emit taskFinished(description, ok, cancelled ? tr("cancelled") : error);
  emit activeCountChanged(activeCount());
}

void TaskManager::cancelAll() {
  for (auto& r : running_) r->feedback->Cancel();
}

bool TaskManager::waitForIdle(int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (!running_.empty()) {
    if (timer.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return true;
}

}  // namespace rivage
