#pragma once

// Thread helpers shared by the flow engine. OpenMP is linked privately into rivage_flow;
// without it everything runs on one thread.
#ifdef _OPENMP
#include <omp.h>
#endif

#include <functional>

namespace rivage::flow::internal {

// 0 means "all cores".
inline int ResolveThreads(int requested) {
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_num_procs();
#else
  (void)requested;
  return 1;
#endif
}

// The calling thread's index in the current parallel region (0 outside one).
inline int ThreadIndex() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

// Runs f(0), …, f(chunks − 1) and returns when all are done: on the calling thread and, when
// chunks > 1, on the workers of one process-wide pool (at most chunks − 1 of them, made on
// first use). f(k) runs on one thread; which thread runs which k is not fixed. An idle worker
// spins for a few tens of microseconds, then sleeps on a condition variable: OpenMP's waiting
// threads spin for milliseconds at every barrier, which on a loaded machine doubled the CPU
// time of a registration whose finest level ran on two threads (docs/benchmarks.md). While
// another thread's ParallelFor holds the pool, the chunks run one after the other here.
// f must not throw.
void ParallelFor(int chunks, const std::function<void(int)>& f);

}  // namespace rivage::flow::internal
