// AVX2 build of the BP kernels (compiled with -mavx2, without FMA so that no multiply-add
// is fused and the bits match the SSE2 build): eight lanes. Only called when the CPU has AVX2.
#include "core/flow/bp_kernels.h"

#include <immintrin.h>

namespace rivage::flow::bp_kernels {
namespace avx2 {
#define RIVAGE_BP_LANES 8
#include "core/flow/bp_kernels_impl.h"
#undef RIVAGE_BP_LANES
}  // namespace avx2

const Kernels& Avx2Kernels() { return avx2::KernelTable("avx2"); }

}  // namespace rivage::flow::bp_kernels
