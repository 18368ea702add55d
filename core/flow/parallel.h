#pragma once

// Thread-count helper shared by the flow engine. OpenMP is linked privately into rivage_flow;
// without it everything runs on one thread.
#ifdef _OPENMP
#include <omp.h>
#endif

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

}  // namespace rivage::flow::internal
