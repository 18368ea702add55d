#include "core/flow/big_block_arena.h"

#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <iterator>

namespace rivage::flow {
namespace {

constexpr size_t kHugePage = size_t{2} << 20;

size_t RoundUp(size_t n, size_t to) { return (n + to - 1) / to * to; }

// The calling thread's CPU time: what faulting a chunk in cost it, whether or not the compute
// threads took its core meanwhile (the host's work on a fault counts as the guest thread's).
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// Reads a byte of every 4 kB page: where the earlier VMs paid for a 4 kB mapping that
// MADV_POPULATE_WRITE has made (better here than on the thread that uses the page). The span
// may be the heap's that register hands back to malloc (GrowHeap): AddressSanitizer would call
// those reads uses after free, so they are not instrumented.
__attribute__((no_sanitize_address)) void Touch(const char* p, size_t length) {
  const volatile char* v = p;
  for (size_t i = 0; i < length; i += 4096) (void)v[i];
}

}  // namespace

BigBlockArena& BigBlockArena::Get() {
  static BigBlockArena* arena = new BigBlockArena;
  return *arena;
}

BigBlockArena::~BigBlockArena() {
  for (const Region& r : regions_) ::munmap(r.base, r.size);
}

char* BigBlockArena::MapRegion(size_t bytes) {
  const size_t size = RoundUp(bytes, kHugePage);
  // One huge page more than asked, then the unaligned ends given back: the region starts on
  // a huge page, so all of it can be backed by them.
  void* raw = ::mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const uintptr_t start = reinterpret_cast<uintptr_t>(raw);
  const uintptr_t base = RoundUp(start, kHugePage);
  if (base > start) ::munmap(raw, base - start);
  const uintptr_t end = start + size + kHugePage;
  if (end > base + size) ::munmap(reinterpret_cast<void*>(base + size), end - (base + size));
  char* region = reinterpret_cast<char*>(base);
#ifdef MADV_HUGEPAGE
  ::madvise(region, size, MADV_HUGEPAGE);
#endif
  regions_.push_back({region, size});
  free_[region] = size;
  return region;
}

void* BigBlockArena::Allocate(size_t bytes) {
  const size_t length = RoundUp(bytes > 0 ? bytes : 1, kAlignment);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = free_.begin();
  while (it != free_.end() && it->second < length) ++it;
  if (it == free_.end()) {
    // Room for what comes next too: untouched pages of a region cost nothing.
    char* region = MapRegion(std::max(length, kMinRegion));
    if (region == nullptr) return nullptr;
    it = free_.find(region);
  }
  char* block = it->first;
  const size_t rest = it->second - length;
  free_.erase(it);
  if (rest > 0) free_[block + length] = rest;
  used_[block] = length;
  used_bytes_ += length;
  peak_used_bytes_ = std::max(peak_used_bytes_, used_bytes_);
  return block;
}

void BigBlockArena::Free(void* p) {
  if (p == nullptr) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto used = used_.find(static_cast<char*>(p));
  if (used == used_.end()) return;  // not ours: nothing to do (never happens in the engine)
  char* start = used->first;
  size_t length = used->second;
  used_.erase(used);
  used_bytes_ -= length;
  // Merged with free neighbours of the same region (two mappings may lie side by side).
  const Region* region = nullptr;
  for (const Region& r : regions_) {
    if (start >= r.base && start < r.base + r.size) region = &r;
  }
  if (region == nullptr) return;  // cannot be: a block lies in the region it was cut from
  auto next = free_.lower_bound(start);
  if (next != free_.begin()) {
    auto prev = std::prev(next);
    if (prev->first + prev->second == start && prev->first >= region->base) {
      start = prev->first;
      length += prev->second;
      free_.erase(prev);
    }
  }
  if (next != free_.end() && start + length == next->first &&
      next->first < region->base + region->size) {
    length += next->second;
    free_.erase(next);
  }
  free_[start] = length;
  if (!retain_) ReleaseEmptyRegions();
}

BigBlockArena::Span BigBlockArena::MapReserve(size_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [start, length] : free_) {
    if (length >= bytes) return {};  // room enough already
  }
  char* region = MapRegion(bytes);
  if (region == nullptr) return {};
  // The bytes asked for, not the region's huge-page tail: each MB faulted in costs.
  return {region, std::min(RoundUp(bytes, kAlignment), free_[region])};
}

void BigBlockArena::FaultIn(Span span, const std::atomic<bool>* stop, PageSizeChoice* choice) {
#ifdef MADV_POPULATE_WRITE
  // A huge page at a time: pages a block's owner has written meanwhile are left as they are.
  // With a choice, all that is left of the span is advised to the page size of the next chunk
  // whenever that changes, so that the pages the compute threads reach first are of that size
  // too (a few calls a run: each takes the address space's lock for writing).
  bool advised = false;
  PageSizeChoice::Page rest = PageSizeChoice::Page::kSmall;
  for (size_t done = 0; done < span.size; done += kHugePage) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) return;
    char* chunk = span.start + done;
    const size_t length = std::min(kHugePage, span.size - done);
    if (choice == nullptr) {
      ::madvise(chunk, length, MADV_POPULATE_WRITE);
      continue;
    }
    const PageSizeChoice::Page page = choice->Next();
    if (!advised || page != rest) {
      AdvisePages({chunk, span.size - done}, page);
      advised = true;
      rest = page;
    }
    const double start = ThreadCpuMs();
    ::madvise(chunk, length, MADV_POPULATE_WRITE);
    Touch(chunk, length);
    if (length == kHugePage) choice->Record(page, ThreadCpuMs() - start);
  }
#else
  (void)span;
  (void)stop;
  (void)choice;
#endif
}

void BigBlockArena::AdvisePages(Span span, PageSizeChoice::Page page) {
#if defined(MADV_HUGEPAGE) && defined(MADV_NOHUGEPAGE)
  if (span.size > 0) {
    ::madvise(span.start, span.size,
              page == PageSizeChoice::Page::kHuge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
  }
#else
  (void)span;
  (void)page;
#endif
}

void BigBlockArena::SetRetain(bool retain) {
  std::lock_guard<std::mutex> lock(mutex_);
  retain_ = retain;
  if (!retain_) ReleaseEmptyRegions();
}

void BigBlockArena::ReleaseEmptyRegions() {
  for (size_t i = 0; i < regions_.size();) {
    const Region r = regions_[i];
    const auto span = free_.find(r.base);
    if (span != free_.end() && span->second == r.size) {
      free_.erase(span);
      ::munmap(r.base, r.size);
      regions_.erase(regions_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
}

size_t BigBlockArena::mapped_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  size_t total = 0;
  for (const Region& r : regions_) total += r.size;
  return total;
}

size_t BigBlockArena::used_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return used_bytes_;
}

size_t BigBlockArena::peak_used_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_used_bytes_;
}

void BigBlockArena::ResetPeak() {
  std::lock_guard<std::mutex> lock(mutex_);
  peak_used_bytes_ = used_bytes_;
}

size_t BigBlockArena::region_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return regions_.size();
}

}  // namespace rivage::flow
