// SSE2 build of the BP kernels (every x86-64 CPU has SSE2): four lanes.
#include "core/flow/bp_kernels.h"

#include <immintrin.h>

namespace rivage::flow::bp_kernels {
namespace sse2 {
#define RIVAGE_BP_LANES 4
#include "core/flow/bp_kernels_impl.h"
#undef RIVAGE_BP_LANES
}  // namespace sse2

const Kernels& Sse2Kernels() { return sse2::KernelTable("sse2"); }

}  // namespace rivage::flow::bp_kernels
