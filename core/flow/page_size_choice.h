#pragma once

namespace rivage::flow {

// Which page size fresh memory is faulted in with, learnt from what each costs on this machine
// (BigBlockArena::FaultIn asks chunk by chunk, 2 MB at a time, and reports each chunk's cost).
// The project's VMs differ: a fresh 2 MB costs ~0.1 ms as a huge page the guest freed a moment
// ago, 1.5–5 ms as one the host has taken back (free page reporting hands the host whole free
// 2 MB blocks), which is most of the time; as 4 kB pages (split from blocks the host still
// backs) 0.5–0.9 ms on the VMs of 2026-12-24 but ~2.4 ms on earlier ones, where each 4 kB
// mapping paid again at its first touch (docs/benchmarks.md, "Eighth round"). So: a first
// chunk of 4 kB pages; if that was cheap, 4 kB pages for the rest; if not, a huge page next,
// and huge pages for as long as each costs less than the 4 kB chunk did.
// Not thread-safe: one faulting thread owns it.
class PageSizeChoice {
 public:
  enum class Page { kHuge, kSmall };
  // A 2 MB chunk of 4 kB pages that costs at most this (ms of the faulting thread's CPU) is
  // cheap: above the 0.5–0.9 ms measured where they are, below the ~2.4 ms where they are not.
  static constexpr double kCheapSmallMs = 1.2;

  // The page size for the next chunk.
  Page Next() const { return small_ ? Page::kSmall : Page::kHuge; }
  // What the chunk just faulted in with `page` (Next()'s answer) cost, in ms per 2 MB.
  void Record(Page page, double ms);
  // true while 4 kB pages are chosen.
  bool small() const { return small_; }
  // true once the choice is final: the first probe was cheap, or a probe of each kind was made
  // and one lost; Record changes nothing after.
  bool decided() const { return decided_; }
  // The costs measured (ms per 2 MB, the last chunk of each kind; -1 when none).
  double huge_ms() const { return huge_ms_; }
  double small_ms() const { return small_ms_; }

 private:
  bool small_ = true;  // the first chunk is the 4 kB probe
  bool decided_ = false;
  double huge_ms_ = -1, small_ms_ = -1;
};

}  // namespace rivage::flow
