// Portable build of the BP kernels: GCC's generic vectors of four floats and no intrinsic, so
// it compiles for any processor (NEON on ARM, SSE2 on x86-64, scalar code elsewhere). The
// only kernels off x86-64; on x86-64 a reference the tests compare the others with.
#include "core/flow/bp_kernels.h"

namespace rivage::flow::bp_kernels {
namespace portable {
#define RIVAGE_BP_LANES 4
#define RIVAGE_BP_PORTABLE
#include "core/flow/bp_kernels_impl.h"
#undef RIVAGE_BP_PORTABLE
#undef RIVAGE_BP_LANES
}  // namespace portable

const Kernels& PortableKernels() { return portable::KernelTable("portable"); }

}  // namespace rivage::flow::bp_kernels
