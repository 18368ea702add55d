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

TEST(FeedbackStage, MapsOntoParentRange) {
  Feedback feedback;
  FeedbackStage stage(&feedback, 0.5, 0.75);
  stage.SetProgress(0.5);
  EXPECT_DOUBLE_EQ(feedback.Progress(), 0.625);
  stage.SetProgress(2.0);
  EXPECT_DOUBLE_EQ(feedback.Progress(), 0.75);
  feedback.Cancel();
  EXPECT_TRUE(stage.IsCancelled());
  EXPECT_THROW(stage.ThrowIfCancelled(), Cancelled);
}

TEST(FeedbackStage, NullParentIsANoOp) {
  FeedbackStage stage(nullptr, 0.0, 1.0);
  EXPECT_NO_THROW(stage.SetProgress(0.5));
  EXPECT_FALSE(stage.IsCancelled());
}

}  // namespace
}  // namespace rivage
