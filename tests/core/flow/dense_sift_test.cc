#include "core/flow/dense_sift.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/flow/bp_kernels.h"
#include "core/util/error.h"
#include "tests/core/flow/byte_agreement.h"
#include "tests/core/flow/test_images.h"

namespace rivage {
namespace {

int ScalarL1(const uint8_t* a, const uint8_t* b) {
  int s = 0;
  for (int i = 0; i < flow::SiftImage::kDims; ++i) s += std::abs(int{a[i]} - int{b[i]});
  return s;
}

TEST(DenseSift, OneDescriptorPerPixel) {
  const cv::Mat image = testing::Texture(40, 30, 1);
  const flow::SiftImage sift = flow::ComputeDenseSift(image, flow::DenseSiftOptions());
  EXPECT_EQ(sift.width, 40);
  EXPECT_EQ(sift.height, 30);
  EXPECT_EQ(sift.data.size(), 40u * 30u * 128u);
  // Textured patches are normalised: every descriptor carries real energy.
  for (int y = 0; y < 30; y += 7) {
    for (int x = 0; x < 40; x += 7) {
      int sum = 0;
      for (int k = 0; k < 128; ++k) sum += sift.at(x, y)[k];
      EXPECT_GT(sum, 500) << x << "," << y;
    }
  }
}

TEST(DenseSift, ShiftEquivariant) {
  // The descriptor of a pixel depends only on its neighbourhood: shifting the image shifts
  // the descriptor field (away from the borders, where replication differs).
  const cv::Mat big = testing::Texture(90, 70, 2);
  const cv::Mat a = testing::Crop(big, 10, 10, 60, 50);
  const cv::Mat b = testing::Crop(big, 17, 6, 60, 50);  // b(x, y) = a(x + 7, y − 4)
  const flow::SiftImage sa = flow::ComputeDenseSift(a, flow::DenseSiftOptions());
  const flow::SiftImage sb = flow::ComputeDenseSift(b, flow::DenseSiftOptions());
  int compared = 0;
  for (int y = 12; y < 50 - 16; ++y) {
    for (int x = 12; x < 60 - 19; ++x) {
      EXPECT_EQ(ScalarL1(sb.at(x, y + 4), sa.at(x + 7, y)), 0) << x << "," << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, 500);
}

TEST(DenseSift, FlatImageGivesZeroDescriptors) {
  const cv::Mat flat(20, 20, CV_8U, cv::Scalar(128));
  const flow::SiftImage sift = flow::ComputeDenseSift(flat, flow::DenseSiftOptions());
  for (uint8_t v : sift.data) ASSERT_EQ(v, 0);
}

TEST(DenseSift, DistanceMatchesScalarL1) {
  const flow::SiftImage s =
      flow::ComputeDenseSift(testing::Texture(16, 16, 3), flow::DenseSiftOptions());
  for (int i = 0; i < 20; ++i) {
    const uint8_t* a = s.at(i % 16, i / 2);
    const uint8_t* b = s.at((i * 7) % 16, (i * 3) % 16);
    EXPECT_EQ(flow::SiftDistance(a, b), ScalarL1(a, b));
  }
}

TEST(DenseSift, DownsampleHalvesAndSmooths) {
  const flow::SiftImage s =
      flow::ComputeDenseSift(testing::Texture(41, 30, 4), flow::DenseSiftOptions());
  const flow::SiftImage d = flow::DownsampleSift(s);
  EXPECT_EQ(d.width, 21);
  EXPECT_EQ(d.height, 15);
  // A constant descriptor field stays constant (the filter is normalised).
  flow::SiftImage c = s;
  for (size_t i = 0; i < c.data.size(); ++i) c.data[i] = static_cast<uint8_t>(i % 128);
  const flow::SiftImage dc = flow::DownsampleSift(c);
  for (int k = 0; k < 128; ++k) EXPECT_EQ(dc.at(10, 7)[k], k);
}

// The release's descriptor blurs a copy: its input stays as it was (it once blurred the
// caller's image in place, so a second call, or the warp of that image, saw it blurred), and
// the same image gives the same bytes on every call and any number of threads.
TEST(DenseSift, ReleaseDescriptorLeavesItsInputAndRepeats) {
  for (const int channels : {1, 3}) {
    SCOPED_TRACE(channels);
    cv::Mat image = testing::Texture(48, 36, 6);
    if (channels == 3) cv::merge(std::vector<cv::Mat>{image, 255 - image, image / 2}, image);
    const cv::Mat before = image.clone();
    flow::DenseSiftOptions options;
    options.descriptor = flow::SiftDescriptor::kRelease;
    const flow::SiftImage first = flow::ComputeDenseSift(image, options, 1);
    EXPECT_EQ(cv::norm(image, before, cv::NORM_INF), 0.0) << "the input image changed";
    for (const int threads : {1, 2, 3}) {
      EXPECT_EQ(flow::ComputeDenseSift(image, options, threads).data, first.data) << threads;
    }
  }
}

TEST(DenseSift, RejectsBadInput) {
  EXPECT_THROW(flow::ComputeDenseSift(cv::Mat(), flow::DenseSiftOptions()), Error);
  EXPECT_THROW(flow::ComputeDenseSift(cv::Mat(8, 8, CV_32F), flow::DenseSiftOptions()), Error);
  flow::DenseSiftOptions bad;
  bad.cell_size = 0;
  EXPECT_THROW(bad.Check(), Error);
}

// The descriptor kernels (SSE2, AVX2, AVX-512) against the scalar definition, on a row whose edges
// clamp and whose length is not a multiple of the lanes: the same bytes.
TEST(DenseSift, DescriptorKernelsMatchTheScalarDefinition) {
  const int w = 37;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> value(0.0f, 0.3f);
  std::vector<float> planes(4 * 8 * w);
  for (float& v : planes) v = value(rng);
  for (int x = 0; x < w; ++x) {  // a flat stretch: the contrast floor's branch
    if (x >= 20 && x < 26) {
      for (int k = 0; k < 32; ++k) planes[k * w + x] *= 0.01f;
    }
  }
  flow::bp_kernels::DescribeArgs args;
  const int offset[4] = {-4, -1, 2, 5};
  for (int j = 0; j < 4; ++j) {
    args.offset[j] = offset[j];
    for (int b = 0; b < 8; ++b) args.rows[j][b] = planes.data() + (j * 8 + b) * w;
  }
  args.width = w;
  args.norm_floor = 0.05f;
  std::vector<uint8_t> expected(static_cast<size_t>(w) * 128);
  for (int x = 0; x < w; ++x) {
    float d[128], n2 = 0;
    for (int k = 0; k < 128; ++k) {
      const int j = k / 32, i = k / 8 % 4, b = k % 8;
      d[k] = args.rows[j][b][std::clamp(x + offset[i], 0, w - 1)];
      n2 += d[k] * d[k];
    }
    const float norm = std::sqrt(n2), scale = 1.0f / std::max(norm, args.norm_floor);
    float c2 = 0;
    for (float& v : d) {
      v = std::min(v * scale, 0.2f);
      c2 += v * v;
    }
    const float out_scale =
        c2 > 0 ? 255.0f * std::min(1.0f, norm / args.norm_floor) / std::sqrt(c2) : 0.0f;
    for (int k = 0; k < 128; ++k) {
      expected[x * 128 + k] = static_cast<uint8_t>(std::min(255.0f, d[k] * out_scale + 0.5f));
    }
  }
  for (const flow::bp_kernels::Kernels* k : flow::bp_kernels::RunnableKernels()) {
    std::vector<uint8_t> out(expected.size(), 7);
    args.out = out.data();
    k->describe_row(args);
    EXPECT_EQ(out, expected) << k->name;
  }
}

// A colour texture (three independent channels), with a flat patch, a saturated one, and a
// stretch where the channels differ by a constant (equal gradients in all three: the ties of
// the strongest-channel choice).
cv::Mat ColourTexture(int width, int height, uint64_t seed) {
  std::vector<cv::Mat> channels;
  for (uint64_t c = 0; c < 3; ++c) channels.push_back(testing::Texture(width, height, seed + c));
  cv::Mat image;
  cv::merge(channels, image);
  image(cv::Rect(2, 2, width / 4, height / 4)).setTo(cv::Scalar(90, 120, 200));
  image(cv::Rect(width / 2, 2, width / 5, height / 5)).setTo(cv::Scalar(255, 255, 255));
  for (int y = height / 2; y < height; ++y) {
    for (int x = 0; x < width / 3; ++x) {
      cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
      p[1] = static_cast<uint8_t>(std::min(255, p[0] + 20));
      p[2] = static_cast<uint8_t>(std::min(255, p[0] + 40));
    }
  }
  return image;
}

testing::ByteAgreement Agreement(const flow::SiftImage& a, const flow::SiftImage& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.data.size() != b.data.size()) return {255, 0};
  return testing::CompareBytes(a.data.data(), b.data.data(), a.data.size());
}

// The release's descriptor in float against its double definition (the release's bytes,
// release_model_test.cc): never more than one apart, equal on at least 99 % of the bytes
// (2026-12-23: at most 3 of 650 000–900 000 bytes differ here, by one; the test prints them).
TEST(DenseSift, ReleaseDescriptorIsWithinAByteOfTheExactDefinition) {
  flow::DenseSiftOptions options;
  options.descriptor = flow::SiftDescriptor::kRelease;
  const cv::Mat gray = testing::Texture(83, 61, 7);
  for (const cv::Mat& image : {ColourTexture(97, 73, 11), gray}) {
    for (int cell : {3, 4}) {
      for (double blur : {1.0, 0.0}) {
        options.cell_size = cell;
        options.blur_sigma = blur;
        const flow::SiftImage fast = flow::ComputeDenseSift(image, options, 2);
        const flow::SiftImage exact = flow::internal::ReleaseDenseSiftExact(image, options, 2);
        const testing::ByteAgreement a = Agreement(fast, exact);
        std::printf(
            "release descriptor, %d channel(s), cell %d, blur %.0f: %zu bytes of %zu differ, by at "
            "most %d\n",
            image.channels(), cell, blur, a.differing, fast.data.size(), a.max_difference);
        EXPECT_LE(a.max_difference, 1) << image.channels() << " " << cell << " " << blur;
        EXPECT_GE(a.equal_share, 0.99) << image.channels() << " " << cell << " " << blur;
      }
    }
  }
  // Each thread walks its own rows through small row caches: the same bytes on 1 or 3 threads.
  const cv::Mat colour = ColourTexture(61, 47, 5);
  EXPECT_EQ(flow::ComputeDenseSift(colour, options, 1).data,
            flow::ComputeDenseSift(colour, options, 3).data);
  // Not trivially so: the descriptors carry contrast.
  const flow::SiftImage s = flow::ComputeDenseSift(gray, options, 1);
  int top = 0;
  for (uint8_t v : s.data) top = std::max(top, int{v});
  EXPECT_GT(top, 100);
}

// The release's pyramid step in float against its double definition, on the release's
// descriptors (odd sizes: the mirrored borders and the last half pixel).
TEST(DenseSift, ReleasePyramidStepIsWithinAByteOfTheExactDefinition) {
  flow::DenseSiftOptions options;
  options.descriptor = flow::SiftDescriptor::kRelease;
  flow::SiftImage level = flow::internal::ReleaseDenseSiftExact(ColourTexture(101, 77, 3), options);
  while (level.width >= 8) {
    const flow::SiftImage fast = flow::DownsampleSiftRelease(level, 2);
    const flow::SiftImage exact = flow::internal::DownsampleSiftReleaseExact(level, 2);
    EXPECT_EQ(exact.width, (level.width + 1) / 2);
    const testing::ByteAgreement a = Agreement(fast, exact);
    std::printf("release pyramid step from %dx%d: %zu bytes of %zu differ, by at most %d\n",
                level.width, level.height, a.differing, fast.data.size(), a.max_difference);
    EXPECT_LE(a.max_difference, 1) << level.width;
    EXPECT_GE(a.equal_share, 0.99) << level.width;
    level = exact;
  }
  // The same bytes on 1 or 3 threads (each with its own row cache).
  const flow::SiftImage fine =
      flow::internal::ReleaseDenseSiftExact(ColourTexture(45, 37, 9), options);
  EXPECT_EQ(flow::DownsampleSiftRelease(fine, 1).data, flow::DownsampleSiftRelease(fine, 3).data);
  // A constant field stays constant through the float Gaussian and resize.
  flow::SiftImage c = level;
  for (size_t i = 0; i < c.data.size(); ++i) c.data[i] = static_cast<uint8_t>(i % 128 * 2);
  const flow::SiftImage dc = flow::DownsampleSiftRelease(c, 1);
  for (size_t i = 0; i < dc.data.size(); ++i) ASSERT_EQ(dc.data[i], i % 128 * 2) << i;
}

// Rows on demand (ComputeSiftFlow's finest level, never whole): ComputeDenseSift's bytes in any
// order of rows and on any number of threads, and the pyramid step made from them is the one
// made from the whole image.
TEST(DenseSift, RowsOnDemandAreTheWholeImagesRows) {
  flow::DenseSiftOptions options;
  options.descriptor = flow::SiftDescriptor::kRelease;
  for (const auto& [w, h] : {std::pair{45, 37}, std::pair{64, 9}, std::pair{7, 20}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const cv::Mat image = ColourTexture(w, h, 11);
    const flow::SiftImage whole = flow::ComputeDenseSift(image, options, 1);
    const flow::ReleaseSiftRows rows(image, options);
    ASSERT_EQ(rows.width(), w);
    ASSERT_EQ(rows.height(), h);
    for (const int threads : {1, 3}) EXPECT_EQ(rows.DescribeAll(threads).data, whole.data);
    // Down, up, then jumps: one cursor, whose caches must not hand out a stale row.
    std::vector<int> order;
    for (int y = 0; y < h; ++y) order.push_back(y);
    for (int y = h - 1; y >= 0; --y) order.push_back(y);
    std::mt19937 random(5);
    for (int i = 0; i < 2 * h; ++i) order.push_back(static_cast<int>(random() % h));
    flow::ReleaseSiftRows::Cursor cursor(rows);
    std::vector<uint8_t> row(static_cast<size_t>(w) * flow::SiftImage::kDims);
    for (const int y : order) {
      cursor.Describe(y, row.data());
      ASSERT_TRUE(std::equal(row.begin(), row.end(), whole.at(0, y))) << "row " << y;
    }
    if (w >= 4 && h >= 4) {
      for (const int threads : {1, 2}) {
        EXPECT_EQ(flow::DownsampleSiftRelease(rows, threads).data,
                  flow::DownsampleSiftRelease(whole, 1).data)
            << threads;
      }
    }
  }
  flow::DenseSiftOptions lowe;
  lowe.descriptor = flow::SiftDescriptor::kLowe;
  EXPECT_THROW(flow::ReleaseSiftRows(ColourTexture(20, 20, 1), lowe), Error);
}

}  // namespace
}  // namespace rivage
