// The real Middlebury "aloe" pair shipped by Debian's opencv-doc (scripts/install-deps.sh
// provides it): SIFT Flow must reach the accuracy of the original release there.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/flow/flow_eval.h"
#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/util/file.h"

namespace rivage {
namespace {

const char kData[] = "/usr/share/doc/opencv-doc/examples/data/";

TEST(Aloe, MatchesTheOriginalReleaseAt320x240) {
  const std::string dir = kData;
  ASSERT_TRUE(FileExists(dir + "aloeGT.png"))
      << dir << "aloeGT.png is missing: run scripts/install-deps.sh";
  const cv::Mat a = flow::ResizeArea(cv::imread(dir + "aloeL.jpg"), 320, 240);
  const cv::Mat b = flow::ResizeArea(cv::imread(dir + "aloeR.jpg"), 320, 240);
  const cv::Mat gt = cv::imread(dir + "aloeGT.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(a.empty() || b.empty() || gt.empty());
  const flow::SiftFlowResult r = flow::ComputeSiftFlow(a, b, cv::Mat(), flow::SiftFlowOptions());
  const flow::FlowErrorStats s = flow::EvaluateAgainstDisparity(r.flow, gt);
  // The original release: median EPE ~0.5 px, ~74 % within 3 px.
  EXPECT_LE(s.median_epe, 0.6);
  EXPECT_GE(s.within_3px, 0.72);
  EXPECT_GT(r.consistent_fraction, 0.7);
  // Stereo: the flow is horizontal on most pixels.
  int vertical = 0;
  for (int y = 0; y < r.flow.rows; ++y) {
    for (int x = 0; x < r.flow.cols; ++x) vertical += r.flow.at<cv::Vec2f>(y, x)[1] != 0;
  }
  EXPECT_LT(vertical, r.flow.total() * 3 / 10);
}

}  // namespace
}  // namespace rivage
