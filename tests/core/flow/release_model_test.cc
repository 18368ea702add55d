// The original release's model (SiftFlowOptions::UseReleaseModel) against the release itself.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/flow/dense_sift.h"
#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/util/file.h"
#include "tests/core/flow/byte_agreement.h"

namespace rivage {
namespace {

// FNV-1a over a descriptor image's bytes.
uint64_t Fingerprint(const flow::SiftImage& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (uint8_t v : s.data) h = (h ^ v) * 0x100000001b3ull;
  return h;
}

const std::string kData = "/usr/share/doc/opencv-doc/examples/data/";

// The release's descriptor and pyramid, byte for byte: fingerprints of what the original
// release (../shared/reference/siftflow-original, harness with SF_DUMP) computed on the same
// 64x48 image (graf1.png, area-resized; PNG in, so both read the same pixels). The release's
// arithmetic is internal::ReleaseDenseSiftExact / DownsampleSiftReleaseExact; what
// registration runs (BuildSiftPyramid, in float) stays within a byte of it.
TEST(DenseSift, ReleaseDescriptorsAndPyramidAreTheOriginalsByteForByte) {
  const std::string path = kData + "graf1.png";
  ASSERT_TRUE(FileExists(path)) << "run scripts/install-deps.sh (opencv-doc)";
  const cv::Mat image = flow::ResizeArea(cv::imread(path), 64, 48);
  flow::SiftFlowOptions options;
  options.UseReleaseModel();
  options.num_threads = 2;
  std::vector<flow::SiftImage> exact = {
      flow::internal::ReleaseDenseSiftExact(image, options.sift, 2)};
  for (int k = 1; k < 4; ++k)
    exact.push_back(flow::internal::DownsampleSiftReleaseExact(exact.back(), 2));
  const uint64_t expected[4] = {0x4573ff551842d3a0ull, 0xab32fda036129a43ull, 0x7468b2979df1bd58ull,
                                0x42382757b2542cc4ull};
  const flow::SiftPyramid pyr = flow::BuildSiftPyramid(image, options);
  ASSERT_EQ(pyr.levels.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(exact[k].width, 64 >> k);
    EXPECT_EQ(Fingerprint(exact[k]), expected[k]) << "level " << k;
    ASSERT_EQ(pyr.levels[k].data.size(), exact[k].data.size());
    const testing::ByteAgreement a = testing::CompareBytes(
        pyr.levels[k].data.data(), exact[k].data.data(), exact[k].data.size());
    EXPECT_LE(a.max_difference, 1) << "level " << k;
    EXPECT_GE(a.equal_share, 0.99) << "level " << k;
  }
}

// The float descriptor and pyramid step against the release's arithmetic on photos at the
// sizes registration runs (320x240, 704x480): within a byte, equal on at least 99 % of the
// bytes (each step from the exact input, so the figures are the step's own). 2026-12-23: the
// descriptor differs on 11, 25 and 65 bytes of 9.8, 9.8 and 43 million, the pyramid's first
// step on 5, 7 and 23 of 2.5, 2.5 and 10.8 million, the coarser ones on at most 2; the test
// prints them.
TEST(DenseSift, ReleaseModelInFloatIsWithinAByteOfTheReleaseOnPhotos) {
  ASSERT_TRUE(FileExists(kData + "graf1.png")) << "run scripts/install-deps.sh (opencv-doc)";
  struct Photo {
    const char* file;
    int width, height;
  };
  for (const Photo& p : {Photo{"graf1.png", 320, 240}, Photo{"aloeL.jpg", 320, 240},
                         Photo{"building.jpg", 704, 480}}) {
    const cv::Mat image = flow::ResizeArea(cv::imread(kData + p.file), p.width, p.height);
    ASSERT_FALSE(image.empty()) << p.file;
    flow::SiftFlowOptions options;
    options.UseReleaseModel();
    const flow::SiftImage fast = flow::ComputeDenseSift(image, options.sift, 2);
    flow::SiftImage exact = flow::internal::ReleaseDenseSiftExact(image, options.sift, 2);
    testing::ByteAgreement a =
        testing::CompareBytes(fast.data.data(), exact.data.data(), exact.data.size());
    std::printf("%s %dx%d descriptor: %zu bytes of %zu differ, by at most %d\n", p.file, p.width,
                p.height, a.differing, fast.data.size(), a.max_difference);
    EXPECT_LE(a.max_difference, 1) << p.file;
    EXPECT_GE(a.equal_share, 0.99) << p.file;
    for (int k = 1; k < 5; ++k) {
      const flow::SiftImage step = flow::DownsampleSiftRelease(exact, 2);
      exact = flow::internal::DownsampleSiftReleaseExact(exact, 2);
      a = testing::CompareBytes(step.data.data(), exact.data.data(), exact.data.size());
      std::printf("%s %dx%d pyramid level %d: %zu bytes of %zu differ, by at most %d\n", p.file,
                  p.width, p.height, k, a.differing, step.data.size(), a.max_difference);
      EXPECT_LE(a.max_difference, 1) << p.file << " level " << k;
      EXPECT_GE(a.equal_share, 0.99) << p.file << " level " << k;
    }
  }
}

}  // namespace
}  // namespace rivage
