// Hard pairs with known truth: a planar scene under a large change of viewpoint (graffiti, from
// Debian's opencv-doc) and photos warped by homographies (rotation, scale, perspective) under
// other light. Floors: at least the original release's within-3-px on each pair (measured with
// ../shared/reference/siftflow-original, docs/benchmarks.md).
#include <gtest/gtest.h>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/flow/flow_eval.h"
#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/core/flow/test_images.h"
#include "tests/support/test_paths.h"

namespace rivage {
namespace {

const std::string kData = "/usr/share/doc/opencv-doc/examples/data/";

flow::FlowErrorStats Register(const cv::Mat& a, const cv::Mat& b, const cv::Mat& truth,
                              const flow::SiftFlowOptions& options) {
  const flow::SiftFlowResult r = flow::ComputeSiftFlow(a, b, cv::Mat(), options);
  return flow::EvaluateAgainstFlow(r.flow, truth);
}

// The default model (the combined one below since 2026-12-23), forward flow only.
flow::SiftFlowOptions ForwardOnly() {
  flow::SiftFlowOptions options;
  options.consistency_threshold = 0;
  return options;
}

// The default until 2026-12-23: Lowe's descriptor, the decimating pyramid, four levels (with
// the multigrid start, as the release runs).
flow::SiftFlowOptions Previous() {
  flow::SiftFlowOptions options = ForwardOnly();
  options.UsePreviousDefaultModel();
  return options;
}

// The release's descriptor and pyramid with a fifth pyramid level (`register --descriptor
// release --pyramid release --levels 5`), built here part by part from the previous default:
// at or above the original release's within 3 px on every hard pair, the three where the
// previous default falls below it (lake, leuven, fruits) included.
flow::SiftFlowOptions Combined() {
  flow::SiftFlowOptions options = Previous();
  options.sift.descriptor = flow::SiftDescriptor::kRelease;
  options.pyramid = flow::SiftPyramidModel::kRelease;
  options.pyramid_levels = 5;
  return options;
}

TEST(HardPairs, TheDefaultIsTheCombinedModel) {
  EXPECT_EQ(ForwardOnly().ModelKey(), Combined().ModelKey());
  EXPECT_NE(Previous().ModelKey(), Combined().ModelKey());
}

TEST(HardPairs, GraffitiAsTheOriginalRelease) {
  ASSERT_TRUE(FileExists(kData + "H1to3p.xml")) << "run scripts/install-deps.sh (opencv-doc)";
  const cv::Mat a = flow::ResizeArea(cv::imread(kData + "graf1.png"), 320, 240);
  const cv::Mat b = flow::ResizeArea(cv::imread(kData + "graf3.png"), 320, 240);
  cv::Mat h;
  cv::FileStorage(kData + "H1to3p.xml", cv::FileStorage::READ)["H13"] >> h;
  ASSERT_FALSE(a.empty() || b.empty() || h.empty());
  // H maps 800x640 pixels; the pair is registered at 320x240.
  const cv::Mat truth = flow::HomographyFlow(cv::Matx33d(h), 320, 240, 800.0 / 320, 640.0 / 240);
  // The original release: median 2.26 px, 62.2 % within 3 px.
  const flow::FlowErrorStats s = Register(a, b, truth, ForwardOnly());
  EXPECT_GT(s.pixels, 70000);
  EXPECT_GE(s.within_3px, 0.622);
  EXPECT_LE(s.median_epe, 2.26);
  // The previous default (Lowe's descriptor) is further above it here (72.8 %, docs/benchmarks.md).
  const flow::FlowErrorStats previous = Register(a, b, truth, Previous());
  EXPECT_GE(previous.within_3px, 0.70);
  EXPECT_LE(previous.median_epe, 2.0);
  // Why: without the multigrid start, BP settles near its zero start (38 % before it came).
  flow::SiftFlowOptions plain = Previous();
  plain.multigrid = false;
  EXPECT_LT(Register(a, b, truth, plain).within_3px, 0.5);
}

struct WarpCase {
  const char* image;
  double degrees, scale, px, py, tx, gain, gamma, offset;
  double original_within_3px;  // the release on the same pair
};

// The photo of `c` at 320x240 warped as `c` says, registered under `options`.
flow::FlowErrorStats RegisterWarped(const WarpCase& c, const flow::SiftFlowOptions& options) {
  const cv::Mat a = flow::ResizeArea(cv::imread(kData + c.image), 320, 240);
  if (a.empty()) throw Error(kData + c.image + ": cannot be read");
  const testing::WarpedPair pair =
      testing::WarpPair(a, testing::ViewChange(160, 120, c.degrees, c.scale, c.px, c.py, c.tx),
                        c.gain, c.gamma, c.offset);
  return Register(pair.a, pair.b, pair.truth, options);
}

TEST(HardPairs, WarpedPhotosAsTheOriginalRelease) {
  const WarpCase cases[] = {
      {"building.jpg", -15, 0.85, 0, 6e-4, 0, 1.2, 0.8, -10, 0.657},
      {"home.jpg", 20, 1.0, -5e-4, 0, 0, 0.7, 1.0, 30, 0.759},
      {"aero1.jpg", 5, 1.3, 0, -5e-4, 10, 1.1, 1.3, 0, 0.949},
  };
  // The previous default reaches the original on these three (not on leuven and fruits).
  for (const WarpCase& c : cases) {
    SCOPED_TRACE(c.image);
    const flow::FlowErrorStats s = RegisterWarped(c, Previous());
    EXPECT_GT(s.pixels, 40000);
    EXPECT_GE(s.within_3px, c.original_within_3px);
  }
}

TEST(HardPairs, CombinedModelReachesTheOriginalOnEveryWarpedPhoto) {
  // original_within_3px: the original release on the same PNGs (bench/flow_hard_table.sh,
  // ../shared/reference/siftflow-original, 2026-12-15).
  const WarpCase cases[] = {
      {"building.jpg", -15, 0.85, 0, 6e-4, 0, 1.2, 0.8, -10, 0.657},
      {"home.jpg", 20, 1.0, -5e-4, 0, 0, 0.7, 1.0, 30, 0.759},
      {"aero1.jpg", 5, 1.3, 0, -5e-4, 10, 1.1, 1.3, 0, 0.949},
      {"leuvenA.jpg", -8, 1.2, 8e-4, 0, 0, 0.9, 1.5, 5, 0.873},
      {"fruits.jpg", 30, 0.9, 0, 0, 0, 1.0, 0.7, 0, 0.233},
  };
  for (const WarpCase& c : cases) {
    SCOPED_TRACE(c.image);
    EXPECT_GE(RegisterWarped(c, Combined()).within_3px, c.original_within_3px);
  }
}

TEST(HardPairs, CombinedModelReachesTheOriginalOnTheLakeFrame) {
  // A Symphony frame turned 10 degrees, scaled 1.15, darker: the previous default reaches 0.828
  // within 3 px, the original release 0.975 (bench/flow_hard_table.sh).
  const cv::Mat a = flow::ResizeArea(
      cv::imread(testing::SourceDir() + "/resources/data/symphony-sample/140106/0005/0785.jpg"),
      320, 240);
  ASSERT_FALSE(a.empty());
  const testing::WarpedPair pair =
      testing::WarpPair(a, testing::ViewChange(160, 120, 10, 1.15, 4e-4, 0), 0.8, 1.2, 10);
  EXPECT_GE(Register(pair.a, pair.b, pair.truth, Combined()).within_3px, 0.975);
}

TEST(HardPairs, CombinedModelReachesTheOriginalOnAloe) {
  const cv::Mat l = flow::ResizeArea(cv::imread(kData + "aloeL.jpg"), 320, 240);
  const cv::Mat r = flow::ResizeArea(cv::imread(kData + "aloeR.jpg"), 320, 240);
  const cv::Mat disparity = cv::imread(kData + "aloeGT.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(l.empty() || r.empty() || disparity.empty());
  const flow::SiftFlowResult flow = flow::ComputeSiftFlow(l, r, cv::Mat(), Combined());
  // The original: 0.736 within 3 px.
  EXPECT_GE(flow::EvaluateAgainstDisparity(flow.flow, disparity).within_3px, 0.736);
}

}  // namespace
}  // namespace rivage
