#include "core/util/feedback.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/util/error.h"

namespace rivage {
namespace {

TEST(Feedback, ClampsAndReportsToListener) {
  std::vector<double> seen;
  Feedback feedback([&](double f, const std::string&) { seen.push_back(f); });
  feedback.SetProgress(0.25, "a");
  feedback.SetProgress(1.5);
  feedback.SetProgress(-1.0);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_DOUBLE_EQ(seen[0], 0.25);
  EXPECT_DOUBLE_EQ(seen[1], 1.0);
  EXPECT_DOUBLE_EQ(seen[2], 0.0);
  EXPECT_EQ(feedback.Message(), "a");
}

TEST(Feedback, CancelThrowsAtSafePoints) {
  Feedback feedback;
  EXPECT_NO_THROW(feedback.ThrowIfCancelled());
  feedback.Cancel();
  EXPECT_TRUE(feedback.IsCancelled());
  EXPECT_THROW(feedback.ThrowIfCancelled(), Cancelled);
}

TEST(FeedbackSub, MapsOntoParentRangeAndSharesCancellation) {
  std::vector<double> seen;
  Feedback feedback([&](double f, const std::string&) { seen.push_back(f); });
  Feedback stage = feedback.Sub(0.5, 0.75);
  stage.SetProgress(0.5, "half");
  EXPECT_DOUBLE_EQ(stage.Progress(), 0.5);
  EXPECT_DOUBLE_EQ(feedback.Progress(), 0.625);
  EXPECT_EQ(feedback.Message(), "half");
  stage.SetProgress(2.0);
  EXPECT_DOUBLE_EQ(feedback.Progress(), 0.75);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_DOUBLE_EQ(seen[0], 0.625);
  EXPECT_FALSE(stage.IsCancelled());
  feedback.Cancel();
  EXPECT_TRUE(stage.IsCancelled());
  EXPECT_THROW(stage.ThrowIfCancelled(), Cancelled);
}

TEST(FeedbackSub, StagesNestAndCancellingAStageLeavesTheParentRunning) {
  Feedback feedback;
  Feedback outer = feedback.Sub(0.0, 0.5);
  Feedback inner = outer.Sub(0.5, 1.0);
  inner.SetProgress(0.5);
  EXPECT_DOUBLE_EQ(outer.Progress(), 0.75);
  EXPECT_DOUBLE_EQ(feedback.Progress(), 0.375);
  inner.Cancel();
  EXPECT_TRUE(inner.IsCancelled());
  EXPECT_FALSE(outer.IsCancelled());
  EXPECT_FALSE(feedback.IsCancelled());
}

TEST(FeedbackSub, NullParentIsAStandaloneFeedback) {
  Feedback stage(nullptr, 0.0, 1.0);
  EXPECT_NO_THROW(stage.SetProgress(0.5));
  EXPECT_DOUBLE_EQ(stage.Progress(), 0.5);
  EXPECT_FALSE(stage.IsCancelled());
  stage.Cancel();
  EXPECT_THROW(stage.ThrowIfCancelled(), Cancelled);
}

// The backward flow of SIFT Flow's check runs beside the forward one on another thread with a
// Watch(): it must stop on a cancel of the whole job, and never call the job's listener.
TEST(FeedbackWatch, SharesCancellationButReportsNothing) {
  std::vector<double> seen;
  Feedback feedback([&](double f, const std::string&) { seen.push_back(f); });
  Feedback stage = feedback.Sub(0.5, 1.0);
  Feedback watch = stage.Watch();
  watch.SetProgress(0.75, "backward");
  EXPECT_DOUBLE_EQ(watch.Progress(), 0.75);
  EXPECT_TRUE(seen.empty());
  EXPECT_DOUBLE_EQ(feedback.Progress(), 0.0);
  EXPECT_EQ(feedback.Message(), "");
  EXPECT_FALSE(watch.IsCancelled());
  feedback.Cancel();
  EXPECT_THROW(watch.ThrowIfCancelled(), Cancelled);
}

}  // namespace
}  // namespace rivage
