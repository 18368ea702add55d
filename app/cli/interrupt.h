#pragma once

#include <functional>
#include <thread>

#include "core/util/feedback.h"

namespace rivage::cli {

// Installed by RunGuarded for every command (app/cli/arg_parser.h): before any guard exists
// (parsing, a command that writes nothing) SIGINT and SIGTERM exit 4 at once, and SIGXFSZ is
// ignored, so that a file size limit shows as a write error (exit 3), as a full disk does.
void InstallInterruptHandlers();

// Ctrl-C for long commands: while an InterruptGuard lives, the first SIGINT or SIGTERM calls
// `on_interrupt` (on a thread of its own, so it may take locks: e.g. engine.CancelAll() or
// feedback.Cancel()), and the work then ends with rivage::Cancelled (exit code 4). A second
// signal ends the process at once with exit code 4. One guard at a time.
class InterruptGuard {
 public:
  explicit InterruptGuard(std::function<void()> on_interrupt);
  // The common case: the signal cancels `feedback`.
  explicit InterruptGuard(Feedback* feedback)
      : InterruptGuard([feedback] { feedback->Cancel(); }) {}
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  bool interrupted() const;

 private:
  std::function<void()> on_interrupt_;
  std::thread watcher_;
};

}  // namespace rivage::cli
