#pragma once

// Thread-count helper shared by the flow engine. OpenMP is linked privately into rivage_flow;
// without it everything runs on one thread.
#ifdef _OPENMP
#include <omp.h>
#endif

namespace rivage::flow_internal {

// 0 means "all cores".
inline int ResolveThreads(int requested) {
#ifdef _OPENMP
  return requested > 0 ? requested : omp_get_num_procs();
#else
  (void)requested;
  return 1;
#endif
}

}  // namespace rivage::flow_internal
