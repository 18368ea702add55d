// SSE2 build of the BP kernels (every x86-64 CPU has SSE2): four lanes.
#include "core/flow/bp_kernels.h"

#include <immintrin.h>

#include <cstdlib>
#include <cstring>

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
                               sse2::TransposeEntry,
                               sse2::DescribeRowEntry};
  return kernels;
}

const Kernels& BestKernels() {
  // RIVAGE_FLOW_KERNELS=sse2 forces the portable kernels (to compare or time them).
  static const Kernels& best = []() -> const Kernels& {
    const char* force = std::getenv("RIVAGE_FLOW_KERNELS");
    if (force != nullptr && std::strcmp(force, "sse2") == 0) return Sse2Kernels();
    return __builtin_cpu_supports("avx2") ? Avx2Kernels() : Sse2Kernels();
  }();
  return best;
}

}  // namespace rivage::bp_kernels
