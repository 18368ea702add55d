#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>

namespace rivage::flow {

// std::allocator replacement for the engine's big buffers (descriptor images, BP messages,
// data costs: tens of MB at 704×480). Blocks of 1 MB and more are 2 MB-aligned and marked
// for transparent huge pages, so they fault in 2 MB at a time: on this project's VMs a 4 kB
// page fault costs ~10 µs, which was a fifth of a registration's run time.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kHugePage = size_t{2} << 20;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    void* p = nullptr;
    if (bytes >= (size_t{1} << 20)) {
      // Not rounded up to whole huge pages: the tail's huge page would be faulted in whole
      // (2.4 MB buffers took 4 MB each); the heap hands the rest of it to other blocks.
      if (posix_memalign(&p, kHugePage, bytes) != 0) p = nullptr;
#ifdef MADV_HUGEPAGE
      if (p != nullptr) madvise(p, (bytes + 4095) / 4096 * 4096, MADV_HUGEPAGE);
#endif
    } else {
      p = std::malloc(bytes > 0 ? bytes : 1);
    }
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { std::free(p); }
  // resize() leaves new elements default-initialised (for numbers: not written), because
  // every user overwrites them; a zeroing pass over tens of MB would be wasted. assign()
  // still fills.
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const HugePageAllocator<U>&) const {
    return false;
  }
};

}  // namespace rivage::flow
