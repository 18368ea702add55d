#pragma once

#include <atomic>
#include <cstddef>
#include <map>
#include <mutex>
#include <vector>

#include "core/flow/page_size_choice.h"

namespace rivage::flow {

// Under AddressSanitizer HugePageAllocator's blocks come from the heap, so that overflows
// are caught: then nothing uses the arena.
#if defined(__SANITIZE_ADDRESS__)
#define RIVAGE_BIG_BLOCK_ARENA 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RIVAGE_BIG_BLOCK_ARENA 0
#endif
#endif
#ifndef RIVAGE_BIG_BLOCK_ARENA
#define RIVAGE_BIG_BLOCK_ARENA 1
#endif
inline constexpr bool kBigBlockArenaInUse = RIVAGE_BIG_BLOCK_ARENA;

// Where the flow engine's big buffers live (descriptor images, BP messages, data costs:
// HugePageAllocator's blocks of 256 kB and more): regions mapped for transparent huge pages,
// carved first-fit, lowest address first, with free neighbours merged. Apart from the process
// heap, whose small long-lived blocks (flows, results) would split a freed descriptor image so
// that the next one of its size takes fresh pages: on this project's VMs a fresh MB costs
// 0.3–2 ms (PageSizeChoice), and the peak of what was ever mapped is what a registration pays
// (docs/benchmarks.md). Thread-safe.
class BigBlockArena {
 public:
  static constexpr size_t kAlignment = 4096;  // every block starts on a page
  static constexpr size_t kMinRegion = size_t{32} << 20;

  // The process's arena (never destroyed: blocks may be freed during exit).
  static BigBlockArena& Get();

  BigBlockArena() = default;
  ~BigBlockArena();
  BigBlockArena(const BigBlockArena&) = delete;
  BigBlockArena& operator=(const BigBlockArena&) = delete;

  // A block of at least `bytes`, page-aligned; nullptr when no memory can be mapped.
  void* Allocate(size_t bytes);
  // `p` from Allocate (nullptr is ignored).
  void Free(void* p);
  // For a run that knows its peak, so that its blocks take pages already there: MapReserve maps
  // one region of at least `bytes` now (nothing when there is room enough) and returns its
  // first `bytes` (not its huge-page tail); FaultIn faults a span in (MADV_POPULATE_WRITE, best
  // effort), lowest address first (where Allocate carves first), without the arena's lock, so
  // that it can run on a thread of its own while the first blocks are in use (a fresh MB costs
  // the faulting thread's time, not the other cores'). Unless
  // SetRetain(true), the region, empty, goes at the next Free.
  struct Span {
    char* start = nullptr;
    size_t size = 0;
  };
  Span MapReserve(size_t bytes);
  // stop (optional): checked between huge pages, so that a caller can end it early. choice
  // (optional): picks the page size chunk by chunk from what each chunk cost (the span's own
  // advice when absent); pass the same one for every span of a run.
  static void FaultIn(Span span, const std::atomic<bool>* stop = nullptr,
                      PageSizeChoice* choice = nullptr);
  // Advises a span to transparent huge pages or to 4 kB ones (for pages not yet faulted in).
  static void AdvisePages(Span span, PageSizeChoice::Page page);
  // true: regions stay mapped when all their blocks are freed (a one-shot process such as
  // rivage-cli register, whose next phase would pay the pages again). false (the default, for
  // the workstation): a region with no block left is unmapped.
  void SetRetain(bool retain);

  size_t mapped_bytes() const;
  size_t used_bytes() const;
  size_t peak_used_bytes() const;  // the most used_bytes() has been (since ResetPeak)
  void ResetPeak();
  size_t region_count() const;

 private:
  struct Region {
    char* base;
    size_t size;
  };
  char* MapRegion(size_t bytes);  // adds the region and its free span; caller holds mutex_
  void ReleaseEmptyRegions();     // caller holds mutex_

  mutable std::mutex mutex_;
  std::vector<Region> regions_;
  std::map<char*, size_t> free_;  // start -> length of free spans (merged within a region)
  std::map<char*, size_t> used_;  // start -> length of blocks handed out
  size_t used_bytes_ = 0;
  size_t peak_used_bytes_ = 0;
  bool retain_ = false;
};

}  // namespace rivage::flow
