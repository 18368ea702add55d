#include "app/cli/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/util/feedback.h"

namespace rivage::cli {
namespace {

TEST(InterruptGuard, CtrlCCancelsTheWorkFromItsOwnThread) {
  Feedback feedback;
  std::atomic<bool> called{false};
  {
    InterruptGuard guard([&] {
      feedback.Cancel();
      called = true;
    });
    EXPECT_FALSE(guard.interrupted());
    ::raise(SIGINT);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!called && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_TRUE(called.load());
    EXPECT_TRUE(guard.interrupted());
    EXPECT_TRUE(feedback.IsCancelled());
  }
  // The previous handler is back once the guard is gone.
  struct sigaction current = {};
  sigaction(SIGINT, nullptr, &current);
  EXPECT_EQ(current.sa_handler, SIG_DFL);
}

}  // namespace
}  // namespace rivage::cli
