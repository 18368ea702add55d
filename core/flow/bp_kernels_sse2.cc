// SSE2 build of the BP kernels (every x86-64 CPU has SSE2): four lanes.
#include "core/flow/bp_kernels.h"

#include <immintrin.h>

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

}  // namespace rivage::flow::bp_kernels
