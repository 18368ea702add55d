#pragma once

#include <functional>
#include <thread>

namespace rivage::cli {

// Ctrl-C for long commands: while an InterruptGuard lives, the first SIGINT or SIGTERM calls
// `on_interrupt` (on a thread of its own, so it may take locks: e.g. engine.CancelAll() or
// feedback.Cancel()), and the work then ends with rivage::Cancelled (exit code 4). A second
// signal ends the process at once with exit code 4. One guard at a time.
class InterruptGuard {
 public:
  explicit InterruptGuard(std::function<void()> on_interrupt);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  bool interrupted() const;

 private:
  std::function<void()> on_interrupt_;
  std::thread watcher_;
};

}  // namespace rivage::cli
