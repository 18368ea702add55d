#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace rivage {
class Feedback;
}

// The one task engine of Rivage: the CLI and the workstation run every long step through it.
namespace rivage::engine {

using task_t = int64_t;  // ids from 1, in the order tasks are added

enum class TaskState { kQueued, kRunning, kDone, kFailed, kCancelled };
const char* TaskStateName(TaskState state);  // "queued", "running", "done", "failed", "cancelled"

struct TaskSpec {
  TaskSpec() = default;
  TaskSpec(std::string name, std::function<void(Feedback& feedback)> run,
           std::vector<task_t> dependencies = {})
      : name(std::move(name)), run(std::move(run)), dependencies(std::move(dependencies)) {}

  std::string name;                             // for people: "register pair 12", ...
  std::function<void(Feedback& feedback)> run;  // worker thread; throws to fail
  std::vector<task_t> dependencies;             // tasks that must be done first
  // Skip-done: the key of the task's inputs and options, and a check, run on the worker just
  // before the task would start, of whether that work is already stored (e.g.
  // `[&] { return project.HasPair(c, k, key); }`). When it returns true the task is not run;
  // it ends done with `skipped` set, and its dependants run.
  std::string key;
  std::function<bool()> is_done;
};

struct TaskStatus {
  task_t id = 0;
  std::string name;
  std::string key;
  TaskState state = TaskState::kQueued;
  bool skipped = false;   // done without running: is_done() said so
  double progress = 0.0;  // [0, 1]
  std::string message;    // the task's latest progress message
  // Failed: the task's exception's message; not run because a dependency failed or was
  // cancelled: "not run: 'NAME' (#ID) failed: ..." / "... was cancelled"; cancelled: "cancelled".
  std::string error;
  double elapsed_s = 0.0;  // running time so far (or in all, once finished)
  double eta_s = -1.0;     // seconds left, from progress so far; -1 when unknown
  bool finished() const {
    return state == TaskState::kDone || state == TaskState::kFailed ||
           state == TaskState::kCancelled;
  }
};

// Every task at one moment, for a progress bar or a jobs panel.
struct EngineSummary {
  int queued = 0;
  int running = 0;
  int done = 0;  // skipped ones included
  int skipped = 0;
  int failed = 0;
  int cancelled = 0;
  // Over all tasks: finished ones count 1, running ones their progress, queued ones 0.
  double progress = 0.0;
  std::string message;  // the latest progress message of a running task
  int total() const { return queued + running + done + failed + cancelled; }
};

struct EngineOptions {
  int threads = 0;  // worker threads; 0: one per core
  // A task's progress reaches the observers at most this often (state changes always do).
  double progress_interval_s = 0.1;
  void Check() const;
};

// A task graph on a pool of worker threads. Tasks run when their dependencies are done, in
// the order they were added among those ready. Each task gets its own Feedback: progress is
// reported through it, and Cancel() cancels it, so a task that polls it every ~0.1 s stops
// within a second. A task that throws fails with that exception, delivered to whoever Wait()s
// for it (never swallowed); its dependants are not run and say why. Thread-safe: tasks may add
// tasks (e.g. one per pair once a view set is known).
class Engine {
 public:
  using Observer = std::function<void(const TaskStatus& status)>;

  explicit Engine(EngineOptions options = {});
  ~Engine();  // cancels every task and waits for the workers
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Throws rivage::Error on an unknown dependency or an empty `run`.
  task_t Add(TaskSpec spec);
  // A queued task is cancelled at once; a running one through its Feedback. Unknown ids and
  // finished tasks are ignored.
  void Cancel(task_t id);
  void CancelAll();  // e.g. on Ctrl-C

  TaskStatus Status(task_t id) const;        // throws rivage::Error on an unknown id
  std::vector<TaskStatus> Statuses() const;  // every task, by id
  EngineSummary Summary() const;
  int threads() const { return static_cast<int>(workers_.size()); }

  // Blocks until the task has finished. Rethrows the task's own exception when it failed,
  // throws rivage::Cancelled when it (or a dependency) was cancelled and rivage::Error (with
  // the status's error) when a dependency failed. Do not call it from a task (it could wait
  // for itself).
  void Wait(task_t id);
  // Blocks until every task has finished (tasks added meanwhile included) and the observers
  // were told, then throws as
  // Wait() for the first failed task by id, else rivage::Cancelled if one was cancelled.
  void WaitAll();
  // Blocks until every task has finished or `timeout_s` passed (< 0: no limit); never throws.
  bool WaitIdle(double timeout_s = -1.0);

  // Observers are called on worker threads (and on the thread of Add/Cancel) after each state
  // change and on progress; they must be quick, must not throw and must not add or remove
  // observers (the GUI posts the status to its own thread).
  int AddObserver(Observer observer);
  void RemoveObserver(int handle);

 private:
  struct Task;
  void WorkerLoop();
  void RunTask(Task* task);
  // With mutex_ held: the task ends in `state`; its dependants become ready or are not run.
  // Appends every status that changed to `changed`.
  void FinishLocked(Task* task, TaskState state, const std::string& error,
                    std::vector<TaskStatus>* changed);
  TaskStatus StatusLocked(const Task& task) const;
  static std::string NotRunReason(const Task& task);
  Task& Find(task_t id) const;
  void Notify(const std::vector<TaskStatus>& changed);
  // Notify(), then lets Wait() return for the tasks that finished: whoever waits sees every
  // observer told first (a progress bar's last line, a GUI's final status).
  void Deliver(const std::vector<TaskStatus>& changed);
  void MakeReadyLocked(task_t id);
  void OnProgress(Task* task, double fraction);
  [[noreturn]] void Rethrow(const Task& task) const;

  EngineOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable work_cv_;
  std::condition_variable done_cv_;
  std::map<task_t, std::unique_ptr<Task>> tasks_;
  std::vector<task_t> ready_;  // a min-heap of ids: first added, first run
  task_t next_id_ = 1;
  int undelivered_ = 0;  // tasks whose final status the observers have not been given yet
  bool stopping_ = false;
  std::mutex observer_mutex_;
  std::map<int, Observer> observers_;
  int next_observer_ = 1;
  std::vector<std::thread> workers_;
};

}  // namespace rivage::engine
