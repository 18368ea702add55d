// SSE2 build of the BP kernels (every x86-64 CPU has SSE2): four lanes.
#include "core/flow/bp_kernels.h"

#include <immintrin.h>

#include <cstdlib>
#include <cstring>

namespace rivage::flow::bp_kernels {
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
                               sse2::DistancesEntry,
                               sse2::TransposeEntry,
                               sse2::DescribeRowEntry};
  return kernels;
}

bool HasAvx2() { return __builtin_cpu_supports("avx2"); }

bool HasAvx512() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
}

const Kernels& BestKernels() {
  static const Kernels& best = []() -> const Kernels& {
    const char* cap = std::getenv("RIVAGE_FLOW_KERNELS");
    const bool sse2_only = cap != nullptr && std::strcmp(cap, "sse2") == 0;
    const bool avx2_only = cap != nullptr && std::strcmp(cap, "avx2") == 0;
    if (!sse2_only && !avx2_only && HasAvx512()) return Avx512Kernels();
    if (!sse2_only && HasAvx2()) return Avx2Kernels();
    return Sse2Kernels();
  }();
  return best;
}

}  // namespace rivage::flow::bp_kernels
