// AVX-512 build of the BP kernels (compiled with -mavx512f/bw/dq/vl and -ffp-contract=off, so
// that no multiply-add is fused and the bits match the SSE2 build): sixteen lanes. Only
// called when the CPU has those extensions.
#include "core/flow/bp_kernels.h"

#include <immintrin.h>

namespace rivage::flow::bp_kernels {
namespace avx512 {
#define RIVAGE_BP_LANES 16
#include "core/flow/bp_kernels_impl.h"
#undef RIVAGE_BP_LANES
}  // namespace avx512

const Kernels& Avx512Kernels() { return avx512::KernelTable("avx512"); }

}  // namespace rivage::flow::bp_kernels
