#include "app/cli/interrupt.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>

#include "app/cli/arg_parser.h"

namespace rivage::cli {
namespace {

// The self-pipe: the handler only writes a byte (async-signal-safe); the watcher reads it.
int g_pipe[2] = {-1, -1};
std::atomic<int> g_signals{0};
struct sigaction g_old_int, g_old_term;

void OnSignal(int) {
  if (g_signals.fetch_add(1) >= 1) _exit(kExitCancelled);  // second Ctrl-C: stop now
  const char byte = 's';
  (void)!write(g_pipe[1], &byte, 1);
}

void ExitCancelled(int) {
  static const char kMessage[] = "\nrivage-cli: cancelled\n";
  (void)!write(STDERR_FILENO, kMessage, sizeof(kMessage) - 1);
  _exit(kExitCancelled);
}

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction action = {};
  action.sa_handler = ExitCancelled;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  signal(SIGXFSZ, SIG_IGN);
}

InterruptGuard::InterruptGuard(std::function<void()> on_interrupt)
    : on_interrupt_(std::move(on_interrupt)) {
  if (pipe2(g_pipe, O_CLOEXEC) != 0) return;
  g_signals.store(0);
  watcher_ = std::thread([this] {
    char byte = 0;
    while (read(g_pipe[0], &byte, 1) == 1) {
      if (byte != 's') return;  // 'q': the guard is going away
      std::fputs("\ninterrupted: stopping (Ctrl-C again to quit at once)\n", stderr);
      if (on_interrupt_) on_interrupt_();
    }
  });
  struct sigaction action = {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  if (!watcher_.joinable()) return;
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  const char quit = 'q';
  (void)!write(g_pipe[1], &quit, 1);
  watcher_.join();
  close(g_pipe[0]);
  close(g_pipe[1]);
  g_pipe[0] = g_pipe[1] = -1;
}

bool InterruptGuard::interrupted() const { return g_signals.load() > 0; }

}  // namespace rivage::cli
