#include "core/flow/dense_sift.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/flow/bp_kernels.h"
#include "core/util/error.h"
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

}  // namespace
}  // namespace rivage
