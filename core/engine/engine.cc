#include "core/engine/engine.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>

#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage::engine {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

constexpr const char* kNotRun = "not run: ";

}  // namespace

const char* TaskStateName(TaskState state) {
  switch (state) {
    case TaskState::kQueued:
      return "queued";
    case TaskState::kRunning:
      return "running";
    case TaskState::kDone:
      return "done";
    case TaskState::kFailed:
      return "failed";
    case TaskState::kCancelled:
      return "cancelled";
  }
  return "failed";
}

void EngineOptions::Check() const {
  RIVAGE_CHECK(threads >= 0,
               "engine: threads must be >= 0 (0: one per core), got " + std::to_string(threads));
  RIVAGE_CHECK(progress_interval_s >= 0.0, "engine: progress_interval_s must be >= 0");
}

struct Engine::Task {
  task_t id = 0;
  TaskSpec spec;
  TaskState state = TaskState::kQueued;
  bool skipped = false;
  std::string error;
  std::exception_ptr exception;
  std::unique_ptr<Feedback> feedback;
  int waiting_for = 0;     // dependencies not yet done
  bool announced = false;  // its "queued" status was delivered: it may start
  bool delivered = false;  // its final status was delivered: Wait() may return
  std::vector<task_t> dependants;
  Clock::time_point start{};
  Clock::time_point end{};
  std::atomic<int64_t> last_notify_ns{0};
};

Engine::Engine(EngineOptions options) : options_(options) {
  options_.Check();
  int n = options_.threads;
  if (n == 0) n = std::max(1u, std::thread::hardware_concurrency());
  workers_.reserve(n);
  for (int i = 0; i < n; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

Engine::~Engine() {
  CancelAll();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  for (std::thread& t : workers_) t.join();
}

Engine::Task& Engine::Find(task_t id) const {
  const auto it = tasks_.find(id);
  if (it == tasks_.end()) throw Error("engine: no task #" + std::to_string(id));
  return *it->second;
}

TaskStatus Engine::StatusLocked(const Task& t) const {
  TaskStatus s;
  s.id = t.id;
  s.name = t.spec.name;
  s.key = t.spec.key;
  s.state = t.state;
  s.skipped = t.skipped;
  s.progress = t.state == TaskState::kDone ? 1.0 : t.feedback->Progress();
  s.message = t.feedback->Message();
  s.error = t.error;
  if (t.state == TaskState::kRunning) {
    s.elapsed_s = Seconds(Clock::now() - t.start);
    if (s.progress >= 0.01) s.eta_s = s.elapsed_s * (1.0 - s.progress) / s.progress;
  } else if (t.start != Clock::time_point{}) {
    s.elapsed_s = Seconds(t.end - t.start);
    if (t.state == TaskState::kDone) s.eta_s = 0.0;
  }
  return s;
}

void Engine::Notify(const std::vector<TaskStatus>& changed) {
  if (changed.empty()) return;
  std::lock_guard<std::mutex> lock(observer_mutex_);
  for (const TaskStatus& status : changed) {
    for (auto& [handle, observer] : observers_) {
      // An observer's failure must not take a worker thread (and the process) down.
      try {
        observer(status);
      } catch (...) {
      }
    }
  }
}

void Engine::OnProgress(Task* task, double fraction) {
  const int64_t now =
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
  const int64_t interval = static_cast<int64_t>(options_.progress_interval_s * 1e9);
  int64_t last = task->last_notify_ns.load();
  if (fraction < 1.0 && now - last < interval) return;
  if (!task->last_notify_ns.compare_exchange_strong(last, now)) return;  // another thread did
  TaskStatus status;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status = StatusLocked(*task);
  }
  Notify({status});
}

task_t Engine::Add(TaskSpec spec) {
  RIVAGE_CHECK(static_cast<bool>(spec.run), "engine: task '" + spec.name + "' has nothing to run");
  std::vector<TaskStatus> changed;
  task_t id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (task_t dep : spec.dependencies) {
      if (tasks_.count(dep) == 0)
        throw Error("engine: task '" + spec.name + "' depends on unknown task #" +
                    std::to_string(dep));
    }
    auto task = std::make_unique<Task>();
    Task* t = task.get();
    t->id = id = next_id_++;
    t->spec = std::move(spec);
    t->feedback = std::make_unique<Feedback>(
        [this, t](double fraction, const std::string&) { OnProgress(t, fraction); });
    tasks_.emplace(id, std::move(task));
    ++undelivered_;
    changed.push_back(StatusLocked(*t));
    const Task* blocker = nullptr;
    for (task_t dep : t->spec.dependencies) {
      Task& d = *tasks_.at(dep);
      if (d.state == TaskState::kDone) continue;
      if (d.state == TaskState::kFailed || d.state == TaskState::kCancelled) {
        blocker = &d;
        break;
      }
      ++t->waiting_for;
      d.dependants.push_back(id);
    }
    if (blocker != nullptr) {
      FinishLocked(t, blocker->state, NotRunReason(*blocker), &changed);
    } else if (stopping_) {
      FinishLocked(t, TaskState::kCancelled, "cancelled", &changed);
    }
  }
  // Observers hear "queued" before the task can start (and report "running").
  Deliver(changed);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Task* t = tasks_.at(id).get();
    t->announced = true;
    if (t->state == TaskState::kQueued && t->waiting_for == 0) MakeReadyLocked(id);
  }
  return id;
}

// Why the dependants of a failed or cancelled task are not run: the first cause, named.
std::string Engine::NotRunReason(const Task& task) {
  if (task.error.rfind(kNotRun, 0) == 0) return task.error;
  return kNotRun + ("'" + task.spec.name + "' (#" + std::to_string(task.id) + ") ") +
         (task.state == TaskState::kFailed ? "failed: " + task.error : "was cancelled");
}

void Engine::MakeReadyLocked(task_t id) {
  ready_.push_back(id);
  std::push_heap(ready_.begin(), ready_.end(), std::greater<>());
  work_cv_.notify_one();
}

void Engine::Deliver(const std::vector<TaskStatus>& changed) {
  Notify(changed);
  std::lock_guard<std::mutex> lock(mutex_);
  for (const TaskStatus& status : changed) {
    if (!status.finished()) continue;
    tasks_.at(status.id)->delivered = true;
    --undelivered_;
  }
  done_cv_.notify_all();
}

void Engine::FinishLocked(Task* task, TaskState state, const std::string& error,
                          std::vector<TaskStatus>* changed) {
  task->state = state;
  task->error = error;
  task->end = Clock::now();
  changed->push_back(StatusLocked(*task));
  for (task_t id : task->dependants) {
    Task& d = *tasks_.at(id);
    if (d.state != TaskState::kQueued) continue;
    if (state == TaskState::kDone) {
      if (--d.waiting_for == 0 && d.announced) MakeReadyLocked(id);
      continue;
    }
    FinishLocked(&d, state, NotRunReason(*task), changed);
  }
  done_cv_.notify_all();
}

void Engine::WorkerLoop() {
  for (;;) {
    Task* task = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_cv_.wait(lock, [&] { return stopping_ || !ready_.empty(); });
      if (ready_.empty()) return;  // stopping, nothing left
      std::pop_heap(ready_.begin(), ready_.end(), std::greater<>());
      task = tasks_.at(ready_.back()).get();
      ready_.pop_back();
      if (task->state != TaskState::kQueued) continue;  // cancelled while queued
      task->state = TaskState::kRunning;
      task->start = Clock::now();
    }
    RunTask(task);
  }
}

void Engine::RunTask(Task* task) {
  {
    TaskStatus running;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running = StatusLocked(*task);
    }
    Notify({running});
  }
  TaskState state = TaskState::kDone;
  std::string error;
  std::exception_ptr exception;
  bool skipped = false;
  try {
    task->feedback->ThrowIfCancelled();
    if (task->spec.is_done && task->spec.is_done()) {
      skipped = true;
    } else {
      task->spec.run(*task->feedback);
    }
  } catch (const Cancelled&) {
    state = TaskState::kCancelled;
    error = "cancelled";
  } catch (const std::exception& e) {
    state = TaskState::kFailed;
    error = e.what();
    exception = std::current_exception();
  } catch (...) {
    state = TaskState::kFailed;
    error = "unknown error (not a std::exception)";
    exception = std::current_exception();
  }
  std::vector<TaskStatus> changed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task->skipped = skipped;
    task->exception = exception;
    FinishLocked(task, state, error, &changed);
  }
  Deliver(changed);
}

void Engine::Cancel(task_t id) {
  std::vector<TaskStatus> changed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = tasks_.find(id);
    if (it == tasks_.end()) return;
    Task* t = it->second.get();
    if (t->state == TaskState::kQueued) {
      FinishLocked(t, TaskState::kCancelled, "cancelled", &changed);
    } else if (t->state == TaskState::kRunning) {
      t->feedback->Cancel();
    }
  }
  Deliver(changed);
}

void Engine::CancelAll() {
  std::vector<TaskStatus> changed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [id, t] : tasks_) {
      if (t->state == TaskState::kQueued) {
        FinishLocked(t.get(), TaskState::kCancelled, "cancelled", &changed);
      } else if (t->state == TaskState::kRunning) {
        t->feedback->Cancel();
      }
    }
  }
  Deliver(changed);
}

TaskStatus Engine::Status(task_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return StatusLocked(Find(id));
}

std::vector<TaskStatus> Engine::Statuses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TaskStatus> out;
  out.reserve(tasks_.size());
  for (const auto& [id, t] : tasks_) out.push_back(StatusLocked(*t));
  return out;
}

EngineSummary Engine::Summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  EngineSummary summary;
  double sum = 0.0;
  for (const auto& [id, t] : tasks_) {
    switch (t->state) {
      case TaskState::kQueued:
        ++summary.queued;
        break;
      case TaskState::kRunning:
        ++summary.running;
        sum += t->feedback->Progress();
        if (const std::string m = t->feedback->Message(); !m.empty()) summary.message = m;
        break;
      case TaskState::kDone:
        ++summary.done;
        summary.skipped += t->skipped ? 1 : 0;
        sum += 1.0;
        break;
      case TaskState::kFailed:
        ++summary.failed;
        sum += 1.0;
        break;
      case TaskState::kCancelled:
        ++summary.cancelled;
        sum += 1.0;
        break;
    }
  }
  summary.progress = tasks_.empty() ? 0.0 : sum / static_cast<double>(tasks_.size());
  return summary;
}

void Engine::Rethrow(const Task& t) const {
  if (t.state == TaskState::kFailed && t.exception) std::rethrow_exception(t.exception);
  if (t.state == TaskState::kCancelled) throw Cancelled();
  throw Error(t.error);
}

void Engine::Wait(task_t id) {
  std::unique_lock<std::mutex> lock(mutex_);
  const Task& t = Find(id);
  done_cv_.wait(lock, [&] { return t.delivered; });
  if (t.state == TaskState::kDone) return;
  Rethrow(t);
}

void Engine::WaitAll() {
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return undelivered_ == 0; });
  const Task* cancelled = nullptr;
  for (const auto& [id, t] : tasks_) {
    // A task that failed on its own (not one that was not run because of it).
    if (t->state == TaskState::kFailed && t->exception) Rethrow(*t);
    if (t->state == TaskState::kCancelled && cancelled == nullptr) cancelled = t.get();
  }
  if (cancelled != nullptr) throw Cancelled();
}

bool Engine::WaitIdle(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto idle = [&] { return undelivered_ == 0; };
  if (timeout_s < 0) {
    done_cv_.wait(lock, idle);
    return true;
  }
  return done_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), idle);
}

int Engine::AddObserver(Observer observer) {
  std::lock_guard<std::mutex> lock(observer_mutex_);
  observers_.emplace(next_observer_, std::move(observer));
  return next_observer_++;
}

void Engine::RemoveObserver(int handle) {
  std::lock_guard<std::mutex> lock(observer_mutex_);
  observers_.erase(handle);
}

}  // namespace rivage::engine
