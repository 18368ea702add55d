#include "core/flow/page_size_choice.h"

namespace rivage::flow {

void PageSizeChoice::Record(Page page, double ms) {
  if (decided_) return;
  if (page == Page::kSmall) {
    small_ms_ = ms;
    if (ms <= kCheapSmallMs || huge_ms_ >= 0) {
      decided_ = true;  // cheap, or huge pages were tried already and cost more
    } else {
      small_ = false;  // try a huge page next
    }
    return;
  }
  huge_ms_ = ms;
  // The memory after an expensive huge page is the host's too (the kernel hands out the blocks
  // it has not reported first): from then on 4 kB pages, if they were cheaper.
  if (small_ms_ >= 0 && ms > small_ms_) {
    small_ = true;
    decided_ = true;
  }
}

}  // namespace rivage::flow
