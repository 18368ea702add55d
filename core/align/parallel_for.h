#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/util/feedback.h"

namespace rivage::align {

inline int ResolveThreadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Runs fn(k, thread) for k in [0, n) on `threads` threads (items handed out one at a time, so
// uneven items balance). Progress goes to stage (may be null); a cancel stops every thread at
// its next item and throws Cancelled; the first exception of any thread is rethrown here.
template <typename Fn>
void ParallelFor(size_t n, int threads, Feedback* stage, const std::string& message, Fn&& fn) {
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const size_t report_every = std::max<size_t>(1, n / 100);
  const auto work = [&](int thread) {
    while (!stop.load()) {
      const size_t k = next.fetch_add(1);
      if (k >= n) return;
      if (stage && stage->IsCancelled()) {
        stop.store(true);
        return;
      }
      try {
        fn(k, thread);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        stop.store(true);
        return;
      }
      const size_t d = done.fetch_add(1) + 1;
      if (stage && d % report_every == 0) stage->SetProgress(static_cast<double>(d) / n, message);
    }
  };
  const int count =
      static_cast<int>(std::min<size_t>(std::max(1, threads), std::max<size_t>(n, 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (stage) {
    stage->ThrowIfCancelled();
    stage->SetProgress(1.0, message);
  }
}

}  // namespace rivage::align
