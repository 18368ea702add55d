// The original release's model (SiftFlowOptions::UseReleaseModel) against the release itself.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/util/file.h"

namespace rivage {
namespace {

// FNV-1a over a descriptor image's bytes.
uint64_t Fingerprint(const flow::SiftImage& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (uint8_t v : s.data) h = (h ^ v) * 0x100000001b3ull;
  return h;
}

// The release's descriptor and pyramid, byte for byte: fingerprints of what the original
// release (../shared/reference/siftflow-original, harness with SF_DUMP) computed on the same
// 64x48 image (graf1.png, area-resized; PNG in, so both read the same pixels).
TEST(DenseSift, ReleaseDescriptorsAndPyramidAreTheOriginalsByteForByte) {
  const std::string path = "/usr/share/doc/opencv-doc/examples/data/graf1.png";
  ASSERT_TRUE(FileExists(path)) << "run scripts/install-deps.sh (opencv-doc)";
  const cv::Mat image = flow::ResizeArea(cv::imread(path), 64, 48);
  flow::SiftFlowOptions options;
  options.UseReleaseModel();
  options.num_threads = 2;
  const flow::SiftPyramid pyr = flow::BuildSiftPyramid(image, options);
  ASSERT_EQ(pyr.levels.size(), 4u);
  const uint64_t expected[4] = {0x4573ff551842d3a0ull, 0xab32fda036129a43ull, 0x7468b2979df1bd58ull,
                                0x42382757b2542cc4ull};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(pyr.levels[k].width, 64 >> k);
    EXPECT_EQ(Fingerprint(pyr.levels[k]), expected[k]) << "level " << k;
  }
}

}  // namespace
}  // namespace rivage
