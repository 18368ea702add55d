#include "core/flow/page_size_choice.h"

#include <gtest/gtest.h>

namespace rivage::flow {
namespace {

using Page = PageSizeChoice::Page;

// A machine whose 4 kB pages are cheap: they are kept without trying a huge page.
TEST(PageSizeChoice, CheapSmallPagesAreKeptAtOnce) {
  PageSizeChoice choice;
  ASSERT_EQ(choice.Next(), Page::kSmall);  // the first chunk is the 4 kB probe
  EXPECT_FALSE(choice.decided());
  choice.Record(Page::kSmall, 0.62);
  EXPECT_TRUE(choice.small());
  EXPECT_TRUE(choice.decided());
  choice.Record(Page::kSmall, 3.0);  // one slow chunk later changes nothing: chosen for good
  EXPECT_EQ(choice.Next(), Page::kSmall);
  EXPECT_DOUBLE_EQ(choice.small_ms(), 0.62);
  EXPECT_LT(choice.huge_ms(), 0);  // never tried
}

// A machine whose 4 kB pages are dear: huge pages are cheaper even when the host has taken
// them back; they stay huge as long as each costs less than the 4 kB probe.
TEST(PageSizeChoice, DearSmallPagesLeadToHugeOnesWhileTheyAreCheaper) {
  PageSizeChoice choice;
  choice.Record(Page::kSmall, 2.4);
  ASSERT_EQ(choice.Next(), Page::kHuge);
  EXPECT_FALSE(choice.decided());
  choice.Record(Page::kHuge, 0.1);
  EXPECT_EQ(choice.Next(), Page::kHuge);
  choice.Record(Page::kHuge, 1.6);  // taken back by the host, still below 2.4
  EXPECT_EQ(choice.Next(), Page::kHuge);
  EXPECT_FALSE(choice.small());
  EXPECT_DOUBLE_EQ(choice.huge_ms(), 1.6);
  EXPECT_DOUBLE_EQ(choice.small_ms(), 2.4);
}

// Huge pages that become dearer than the 4 kB probe: 4 kB pages for the rest, for good.
TEST(PageSizeChoice, HugePagesDearerThanTheProbeGiveWayForGood) {
  PageSizeChoice choice;
  choice.Record(Page::kSmall, 1.5);
  choice.Record(Page::kHuge, 0.1);
  choice.Record(Page::kHuge, 4.3);
  EXPECT_EQ(choice.Next(), Page::kSmall);
  EXPECT_TRUE(choice.small());
  EXPECT_TRUE(choice.decided());
  choice.Record(Page::kSmall, 9.0);
  EXPECT_EQ(choice.Next(), Page::kSmall);
}

// The threshold itself: at kCheapSmallMs 4 kB pages are cheap, above it a huge page is tried.
TEST(PageSizeChoice, TheCheapThresholdIsInclusive) {
  PageSizeChoice at, above;
  at.Record(Page::kSmall, PageSizeChoice::kCheapSmallMs);
  above.Record(Page::kSmall, PageSizeChoice::kCheapSmallMs * 1.01);
  EXPECT_EQ(at.Next(), Page::kSmall);
  EXPECT_EQ(above.Next(), Page::kHuge);
}

}  // namespace
}  // namespace rivage::flow
