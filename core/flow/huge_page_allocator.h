#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>

#include "core/flow/big_block_arena.h"

namespace rivage::flow {

// std::allocator replacement for the engine's big buffers (descriptor images, BP messages,
// data costs: tens of MB at 704×480). Blocks of 256 kB and more come from BigBlockArena, whose
// regions are marked for transparent huge pages (on this project's VMs a 4 kB page fault costs
// ~10 µs, which was a fifth of a registration's run time) and kept apart from the heap's small
// blocks (under AddressSanitizer, from the heap: kBigBlockArenaInUse).

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kBig = size_t{256} << 10;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    void* p = kBigBlockArenaInUse && bytes >= kBig ? BigBlockArena::Get().Allocate(bytes)
                                                   : std::malloc(bytes > 0 ? bytes : 1);
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    if (kBigBlockArenaInUse && n * sizeof(T) >= kBig) {
      BigBlockArena::Get().Free(p);
    } else {
      std::free(p);
    }
  }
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
