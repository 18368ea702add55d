#include "core/flow/big_block_arena.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <thread>
#include <utility>
#include <vector>

#include "core/flow/huge_page_allocator.h"

namespace rivage::flow {
namespace {

constexpr size_t kMB = size_t{1} << 20;

bool Overlap(const std::pair<char*, size_t>& a, const std::pair<char*, size_t>& b) {
  return a.first < b.first + b.second && b.first < a.first + a.second;
}

TEST(BigBlockArena, BlocksArePageAlignedDisjointAndWritable) {
  BigBlockArena arena;
  std::vector<std::pair<char*, size_t>> blocks;
  for (size_t bytes : {kMB, 3 * kMB + 5, size_t{300000}, 40 * kMB, size_t{1}}) {
    char* p = static_cast<char*>(arena.Allocate(bytes));
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % BigBlockArena::kAlignment, 0u);
    std::memset(p, 0x5a, bytes);  // every byte asked for is there
    for (const auto& other : blocks) EXPECT_FALSE(Overlap({p, bytes}, other));
    blocks.emplace_back(p, bytes);
  }
  EXPECT_EQ(arena.used_bytes(), (kMB) + (3 * kMB + 4096) + 303104 + 40 * kMB + 4096);
  for (const auto& b : blocks) arena.Free(b.first);
  EXPECT_EQ(arena.used_bytes(), 0u);
}

TEST(BigBlockArena, FreedNeighboursMergeSoALargerBlockTakesTheirPlace) {
  BigBlockArena arena;
  arena.SetRetain(true);
  BigBlockArena::FaultIn(arena.MapReserve(24 * kMB));
  ASSERT_EQ(arena.region_count(), 1u);
  const size_t mapped = arena.mapped_bytes();
  EXPECT_EQ(mapped, 24 * kMB);
  char* a = static_cast<char*>(arena.Allocate(8 * kMB));
  char* b = static_cast<char*>(arena.Allocate(8 * kMB));
  char* c = static_cast<char*>(arena.Allocate(4 * kMB));  // keeps the tail apart
  EXPECT_EQ(b, a + 8 * kMB);                              // first fit, lowest address first
  arena.Free(b);
  arena.Free(a);
  // 16 MB: only the two freed blocks, merged, hold it within the reserved region.
  char* d = static_cast<char*>(arena.Allocate(16 * kMB));
  EXPECT_EQ(d, a);
  EXPECT_EQ(arena.mapped_bytes(), mapped);
  // Nothing fits now: a new region is mapped (at least kMinRegion).
  char* e = static_cast<char*>(arena.Allocate(6 * kMB));
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(arena.region_count(), 2u);
  EXPECT_EQ(arena.mapped_bytes(), mapped + BigBlockArena::kMinRegion);
  for (char* p : {c, d, e}) arena.Free(p);
  EXPECT_EQ(arena.region_count(), 2u);  // retained
}

TEST(BigBlockArena, WithoutRetainAnEmptyRegionIsUnmapped) {
  BigBlockArena arena;
  void* p = arena.Allocate(2 * kMB);
  void* q = arena.Allocate(2 * kMB);
  EXPECT_EQ(arena.region_count(), 1u);
  arena.Free(p);
  EXPECT_EQ(arena.region_count(), 1u);  // q still lives there
  arena.Free(q);
  EXPECT_EQ(arena.region_count(), 0u);
  EXPECT_EQ(arena.mapped_bytes(), 0u);
  // Retained regions go once retaining stops.
  arena.SetRetain(true);
  arena.Free(arena.Allocate(kMB));
  EXPECT_EQ(arena.region_count(), 1u);
  arena.SetRetain(false);
  EXPECT_EQ(arena.region_count(), 0u);
}

TEST(BigBlockArena, FreeIgnoresNullAndForeignPointers) {
  BigBlockArena arena;
  arena.Free(nullptr);
  int local = 0;
  arena.Free(&local);
  EXPECT_EQ(arena.used_bytes(), 0u);
}

TEST(BigBlockArena, ThreadsGetDisjointBlocks) {
  BigBlockArena arena;
  arena.SetRetain(true);
  std::vector<std::pair<char*, size_t>> kept[2];
  auto work = [&](int t) {
    for (int i = 0; i < 200; ++i) {
      const size_t bytes = (static_cast<size_t>(i % 7) + 1) * 300000;
      char* p = static_cast<char*>(arena.Allocate(bytes));
      ASSERT_NE(p, nullptr);
      std::memset(p, t, bytes);
      if (i % 3 == 0) {
        kept[t].emplace_back(p, bytes);
      } else {
        EXPECT_EQ(p[bytes - 1], static_cast<char>(t));  // no other thread wrote into it
        arena.Free(p);
      }
    }
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  for (const auto& a : kept[0]) {
    for (const auto& b : kept[1]) EXPECT_FALSE(Overlap(a, b));
  }
  for (const auto& list : kept) {
    for (const auto& b : list) {
      EXPECT_TRUE(std::all_of(b.first, b.first + b.second,
                              [&](char v) { return v == (&list == &kept[0] ? 0 : 1); }));
      arena.Free(b.first);
    }
  }
  EXPECT_EQ(arena.used_bytes(), 0u);
}

// The engine's vectors: big ones from the process arena (unless under AddressSanitizer), small
// ones from the heap; both hand back what they took.
// The reserve's two steps (rivage-cli register faults the region in on a thread of its own while
// the first blocks are in use): the mapped span holds the blocks that follow, a second reserve
// with room enough maps nothing, and the peak of what was in use is kept until reset.
TEST(BigBlockArena, MapReserveThenFaultInHoldsTheBlocksThatFollow) {
  BigBlockArena arena;
  arena.SetRetain(true);
  const BigBlockArena::Span span = arena.MapReserve(40 * kMB);
  ASSERT_NE(span.start, nullptr);
  EXPECT_GE(span.size, 40 * kMB);
  EXPECT_EQ(arena.region_count(), 1u);
  std::thread fault([&] { BigBlockArena::FaultIn(span); });
  char* a = static_cast<char*>(arena.Allocate(10 * kMB));
  std::memset(a, 0x11, 10 * kMB);  // written while the other thread faults pages in
  fault.join();
  char* b = static_cast<char*>(arena.Allocate(25 * kMB));
  for (char* p : {a, b}) {
    EXPECT_GE(p, span.start);
    EXPECT_LE(p + 10 * kMB, span.start + span.size);
  }
  EXPECT_EQ(a[0], 0x11);  // faulting in leaves written pages as they are
  EXPECT_EQ(a[10 * kMB - 1], 0x11);
  EXPECT_EQ(arena.MapReserve(4 * kMB).start, nullptr);  // 5 MB still free
  EXPECT_EQ(arena.region_count(), 1u);
  EXPECT_EQ(arena.peak_used_bytes(), 35 * kMB);
  arena.Free(b);
  EXPECT_EQ(arena.peak_used_bytes(), 35 * kMB);
  arena.ResetPeak();
  EXPECT_EQ(arena.peak_used_bytes(), 10 * kMB);
  arena.Free(a);
  BigBlockArena::FaultIn({});  // nothing to do
}

// With a PageSizeChoice, FaultIn probes, chooses and faults the whole span in, and leaves what
// another thread wrote meanwhile as it was, whichever page size it chose (here: whatever this
// machine's pages cost).
TEST(BigBlockArena, FaultInWithAChoiceFaultsTheSpanInAndKeepsWhatWasWritten) {
  BigBlockArena arena;
  arena.SetRetain(true);
  const BigBlockArena::Span span = arena.MapReserve(12 * kMB);
  ASSERT_NE(span.start, nullptr);
  BigBlockArena::AdvisePages(span, PageSizeChoice::Page::kSmall);
  char* a = static_cast<char*>(arena.Allocate(12 * kMB));
  ASSERT_EQ(a, span.start);
  std::memset(a + 5 * kMB, 0x22, kMB);  // before the thread reaches it
  PageSizeChoice choice;
  BigBlockArena::FaultIn(span, nullptr, &choice);
  EXPECT_GE(choice.small_ms(), 0);  // the first chunk is always the 4 kB probe
  if (!choice.small()) {
    EXPECT_GE(choice.huge_ms(), 0);
  }
  for (size_t i = 5 * kMB; i < 6 * kMB; i += 4096) ASSERT_EQ(a[i], 0x22);
  EXPECT_EQ(a[0], 0);  // faulted in: fresh pages read as zeros
  EXPECT_EQ(a[12 * kMB - 1], 0);
  // A stop asked for before the start faults nothing in and records nothing.
  std::atomic<bool> stop{true};
  PageSizeChoice untouched;
  BigBlockArena::FaultIn(span, &stop, &untouched);
  EXPECT_LT(untouched.small_ms(), 0);
  arena.Free(a);
}

TEST(HugePageAllocator, BigVectorsLiveInTheArenaSmallOnesDoNot) {
  BigBlockArena& arena = BigBlockArena::Get();
  const size_t before = arena.used_bytes();
  {
    std::vector<float, HugePageAllocator<float>> big(kMB);  // 4 MB
    std::vector<float, HugePageAllocator<float>> small(1000);
    big.back() = 1.0f;
    small.back() = 2.0f;
    EXPECT_EQ(arena.used_bytes(), before + (kBigBlockArenaInUse ? 4 * kMB : 0));
  }
  EXPECT_EQ(arena.used_bytes(), before);
}

}  // namespace
}  // namespace rivage::flow
