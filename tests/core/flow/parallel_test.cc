#include "core/flow/parallel.h"

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace rivage {
namespace {

// Every chunk runs exactly once, also when callers on several threads share the pool (each
// then runs either on the pool or alone) and when calls follow each other closely.
TEST(ParallelFor, RunsEveryChunkOnceFromAnyNumberOfCallers) {
  for (int chunks : {0, 1, 2, 3, 7, 64}) {
    std::vector<std::atomic<int>> runs(chunks);
    flow::internal::ParallelFor(chunks, [&](int k) { runs[k].fetch_add(1); });
    for (int k = 0; k < chunks; ++k) EXPECT_EQ(runs[k].load(), 1) << chunks << " " << k;
  }
  constexpr int kCallers = 4, kCalls = 300, kChunks = 5;
  std::vector<std::vector<int>> sums(kCallers, std::vector<int>(kCalls, 0));
  std::vector<std::thread> callers;
  for (int c = 0; c < kCallers; ++c) {
    callers.emplace_back([&, c] {
      for (int i = 0; i < kCalls; ++i) {
        std::atomic<int> sum{0};
        flow::internal::ParallelFor(kChunks, [&](int k) { sum.fetch_add(1 << k); });
        sums[c][i] = sum.load();
      }
    });
  }
  for (std::thread& t : callers) t.join();
  for (int c = 0; c < kCallers; ++c) {
    for (int i = 0; i < kCalls; ++i) ASSERT_EQ(sums[c][i], (1 << kChunks) - 1) << c << " " << i;
  }
}

// The chunks do run side by side: two chunks that each wait for the other finish (on one
// thread this would never end; the test's timeout would catch it).
TEST(ParallelFor, RunsChunksConcurrently) {
  std::atomic<int> arrived{0};
  flow::internal::ParallelFor(2, [&](int) {
    arrived.fetch_add(1);
    while (arrived.load() < 2) std::this_thread::yield();
  });
  EXPECT_EQ(arrived.load(), 2);
}

}  // namespace
}  // namespace rivage
