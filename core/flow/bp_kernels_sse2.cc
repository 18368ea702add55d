// SSE2 build of the BP kernels (every x86-64 CPU has SSE2): four lanes.
#include "core/flow/bp_kernels.h"

#include <immintrin.h>

namespace rivage::bp_kernels {
namespace sse2 {
#define RIVAGE_BP_LANES 4
#include "core/flow/bp_kernels_impl.h"
#undef RIVAGE_BP_LANES
}  // namespace sse2

const Kernels& Sse2Kernels() {
  static const Kernels kernels{"sse2",
                               4,
                               sse2::SweepEntry,
                               sse2::BeliefEntry,
                               sse2::CrossEntry,
                               sse2::DecodeEntry,
                               sse2::DistancesEntry,
                               sse2::TransposeEntry};
  return kernels;
}

const Kernels& BestKernels() {
  static const Kernels& best = __builtin_cpu_supports("avx2") ? Avx2Kernels() : Sse2Kernels();
  return best;
}

}  // namespace rivage::bp_kernels
