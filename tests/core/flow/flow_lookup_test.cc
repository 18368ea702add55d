#include "core/flow/flow_lookup.h"

#include <gtest/gtest.h>

#include "core/util/error.h"

namespace rivage {
namespace {

// A flow whose every pixel moves by (x/10 + 2, -1): smooth, so bilinear reads are exact.
cv::Mat ShearFlow() {
  cv::Mat flow(20, 30, CV_32FC2);
  for (int y = 0; y < flow.rows; ++y)
    for (int x = 0; x < flow.cols; ++x) flow.at<cv::Vec2f>(y, x) = cv::Vec2f(x / 10.f + 2.f, -1.f);
  return flow;
}

TEST(FlowLookup, ForwardAddsTheBilinearFlow) {
  const cv::Mat flow = ShearFlow();
  const auto q = flow::FlowForward(flow, {5.5f, 7.25f});
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR(q->x, 5.5f + 0.55f + 2.f, 1e-5);
  EXPECT_NEAR(q->y, 6.25f, 1e-5);
  EXPECT_FALSE(flow::FlowForward(flow, {-0.5f, 3.f}).has_value());
  EXPECT_FALSE(flow::FlowForward(flow, {3.f, 19.5f}).has_value());
  EXPECT_TRUE(
      flow::FlowForward(flow, {29.f, 19.f}).has_value());  // the last pixel centre is inside
}

TEST(FlowLookup, BackwardFindsThePixelThatLandsNearest) {
  const cv::Mat flow = ShearFlow();
  // Pixel (10, 8) lands on (13, 7).
  const auto p = flow::FlowBackward(flow, {13.f, 7.f});
  ASSERT_TRUE(p.has_value());
  EXPECT_FLOAT_EQ(p->x, 10.f);
  EXPECT_FLOAT_EQ(p->y, 8.f);
  // Nothing lands within 3 px of a point left of the moved image.
  EXPECT_FALSE(flow::FlowBackward(flow, {-2.f, 5.f}).has_value());  // pixel 0 lands at x = 2
  EXPECT_FALSE(flow::FlowBackward(cv::Mat(), {1.f, 1.f}).has_value());
}

TEST(FlowLookup, RefusesAFlowOfTheWrongType) {
  const cv::Mat wrong(4, 4, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(flow::FlowForward(wrong, {1.f, 1.f}), Error);
  EXPECT_THROW(flow::FlowBackward(wrong, {1.f, 1.f}), Error);
}

}  // namespace
}  // namespace rivage
