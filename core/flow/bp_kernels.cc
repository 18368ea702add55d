// Which BP kernels run: the widest this processor has. The x86 builds exist only where CMake
// compiled them (RIVAGE_FLOW_X86_KERNELS, on x86-64); elsewhere the portable build runs.
#include "core/flow/bp_kernels.h"

#include <cstdlib>
#include <cstring>

namespace rivage::flow::bp_kernels {

#if defined(RIVAGE_FLOW_X86_KERNELS)
bool HasAvx2() { return __builtin_cpu_supports("avx2"); }

bool HasAvx512() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
}
#else
bool HasAvx2() { return false; }
bool HasAvx512() { return false; }
#endif

std::vector<const Kernels*> RunnableKernels() {
  std::vector<const Kernels*> kernels = {&PortableKernels()};
#if defined(RIVAGE_FLOW_X86_KERNELS)
  kernels.push_back(&Sse2Kernels());
  if (HasAvx2()) kernels.push_back(&Avx2Kernels());
  if (HasAvx512()) kernels.push_back(&Avx512Kernels());
#endif
  return kernels;
}

const Kernels& BestKernels() {
  static const Kernels& best = []() -> const Kernels& {
    const char* cap = std::getenv("RIVAGE_FLOW_KERNELS");
    if (cap != nullptr && std::strcmp(cap, "portable") == 0) return PortableKernels();
#if defined(RIVAGE_FLOW_X86_KERNELS)
    const bool sse2_only = cap != nullptr && std::strcmp(cap, "sse2") == 0;
    const bool avx2_only = cap != nullptr && std::strcmp(cap, "avx2") == 0;
    if (!sse2_only && !avx2_only && HasAvx512()) return Avx512Kernels();
    if (!sse2_only && HasAvx2()) return Avx2Kernels();
    return Sse2Kernels();
#else
    return PortableKernels();
#endif
  }();
  return best;
}

}  // namespace rivage::flow::bp_kernels
