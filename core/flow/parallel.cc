#include "core/flow/parallel.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace rivage::flow::internal {
namespace {

inline void Pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// About 30-60 µs of pause instructions: longer than the gap between two sweeps of a level,
// far shorter than OpenMP's default spin.
constexpr int kSpins = 2000;

class Pool {
 public:
  // Never destroyed: its workers wait on its members until the process ends.
  static Pool& Get() {
    static Pool* pool = new Pool;
    return *pool;
  }

  bool TryRun(int chunks, const std::function<void(int)>& f) {
    std::unique_lock<std::mutex> run(run_mutex_, std::try_to_lock);
    if (!run.owns_lock()) return false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      while (static_cast<int>(workers_.size()) < chunks - 1) {
        workers_.emplace_back([this] { Work(); });
        workers_.back().detach();
      }
    }
    job_ = &f;
    remaining_.store(chunks, std::memory_order_relaxed);
    // A new generation with no chunk taken yet: workers claim chunks from this ticket.
    const uint64_t gen = (ticket_.load(std::memory_order_relaxed) >> 32) + 1;
    ticket_.store(Ticket(gen, chunks, 0), std::memory_order_release);
    {
      std::lock_guard<std::mutex> lock(mutex_);  // a worker about to sleep sees the ticket
    }
    wake_.notify_all();
    RunChunks(gen);
    for (int i = 0; i < kSpins && remaining_.load(std::memory_order_acquire) > 0; ++i) Pause();
    if (remaining_.load(std::memory_order_acquire) > 0) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [&] { return remaining_.load(std::memory_order_acquire) == 0; });
    }
    return true;
  }

 private:
  static uint64_t Ticket(uint64_t gen, int chunks, int next) {
    return gen << 32 | static_cast<uint64_t>(chunks) << 16 | static_cast<uint64_t>(next);
  }

  // Claims and runs chunks of generation `gen` until none is left.
  void RunChunks(uint64_t gen) {
    uint64_t t = ticket_.load(std::memory_order_acquire);
    while (true) {
      const int chunks = static_cast<int>(t >> 16 & 0xffff), next = static_cast<int>(t & 0xffff);
      if (t >> 32 != gen || next >= chunks) return;
      if (!ticket_.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel)) continue;
      (*job_)(next);
      if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lock(mutex_);  // the caller may be about to sleep
        done_.notify_one();
      }
      t = ticket_.load(std::memory_order_acquire);
    }
  }

  void Work() {
    uint64_t seen = 0;
    while (true) {
      uint64_t gen = ticket_.load(std::memory_order_acquire) >> 32;
      for (int i = 0; i < kSpins && gen == seen; ++i) {
        Pause();
        gen = ticket_.load(std::memory_order_acquire) >> 32;
      }
      if (gen == seen) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return ticket_.load(std::memory_order_acquire) >> 32 != seen; });
        gen = ticket_.load(std::memory_order_acquire) >> 32;
      }
      seen = gen;
      RunChunks(gen);
    }
  }

  std::mutex run_mutex_;  // one ParallelFor at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<uint64_t> ticket_{0};  // generation << 32 | chunks << 16 | next chunk
  std::atomic<int> remaining_{0};
};

}  // namespace

void ParallelFor(int chunks, const std::function<void(int)>& f) {
  if (chunks <= 1 || !Pool::Get().TryRun(chunks, f)) {
    for (int k = 0; k < chunks; ++k) f(k);
  }
}

}  // namespace rivage::flow::internal
