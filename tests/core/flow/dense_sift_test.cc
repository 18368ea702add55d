#include "core/flow/dense_sift.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "tests/core/flow/test_images.h"

namespace rivage {
namespace {

int ScalarL1(const uint8_t* a, const uint8_t* b) {
  int s = 0;
  for (int i = 0; i < SiftImage::kDims; ++i) s += std::abs(int{a[i]} - int{b[i]});
  return s;
}

TEST(DenseSift, OneDescriptorPerPixel) {
  const cv::Mat image = testing::Texture(40, 30, 1);
  const SiftImage sift = ComputeDenseSift(image, DenseSiftOptions());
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
  const SiftImage sa = ComputeDenseSift(a, DenseSiftOptions());
  const SiftImage sb = ComputeDenseSift(b, DenseSiftOptions());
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
  const SiftImage sift = ComputeDenseSift(flat, DenseSiftOptions());
  for (uint8_t v : sift.data) ASSERT_EQ(v, 0);
}

TEST(DenseSift, DistanceMatchesScalarL1) {
  const SiftImage s = ComputeDenseSift(testing::Texture(16, 16, 3), DenseSiftOptions());
  for (int i = 0; i < 20; ++i) {
    const uint8_t* a = s.at(i % 16, i / 2);
    const uint8_t* b = s.at((i * 7) % 16, (i * 3) % 16);
    EXPECT_EQ(SiftDistance(a, b), ScalarL1(a, b));
  }
}

TEST(DenseSift, DownsampleHalvesAndSmooths) {
  const SiftImage s = ComputeDenseSift(testing::Texture(41, 30, 4), DenseSiftOptions());
  const SiftImage d = DownsampleSift(s);
  EXPECT_EQ(d.width, 21);
  EXPECT_EQ(d.height, 15);
  // A constant descriptor field stays constant (the filter is normalised).
  SiftImage c = s;
  for (size_t i = 0; i < c.data.size(); ++i) c.data[i] = static_cast<uint8_t>(i % 128);
  const SiftImage dc = DownsampleSift(c);
  for (int k = 0; k < 128; ++k) EXPECT_EQ(dc.at(10, 7)[k], k);
}

TEST(DenseSift, RejectsBadInput) {
  EXPECT_THROW(ComputeDenseSift(cv::Mat(), DenseSiftOptions()), Error);
  EXPECT_THROW(ComputeDenseSift(cv::Mat(8, 8, CV_32F), DenseSiftOptions()), Error);
  DenseSiftOptions bad;
  bad.cell_size = 0;
  EXPECT_THROW(bad.Check(), Error);
}

}  // namespace
}  // namespace rivage
