#include "core/flow/bicubic.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/flow/byte_agreement.h"

namespace rivage {
namespace {

TEST(Bicubic, WeightsAreNormalisedAndMirrorTheBorders) {
  const flow::ResizeTaps t = flow::BicubicTaps(10, 5, 0.5);
  EXPECT_EQ(t.taps, 10);  // the kernel stretched to 8 samples, + 2
  for (int o = 0; o < 5; ++o) {
    double sum = 0;
    for (int k = 0; k < t.taps; ++k) {
      sum += t.weight[o * t.taps + k];
      EXPECT_GE(t.index[o * t.taps + k], 0);
      EXPECT_LT(t.index[o * t.taps + k], 10);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(Bicubic, UpsamplingKeepsARampAwayFromTheBorders) {
  // The cubic reproduces linear functions: out(o) = in at (o + 0.5) / 2 − 0.5.
  const int w = 12, h = 3;
  std::vector<double> in(w * h), out(2 * w * 2 * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) in[y * w + x] = 3.0 * x - 7.0;
  }
  flow::BicubicResize(in.data(), w, h, 2 * w, 2 * h, 2.0, 2.0, out.data());
  for (int x = 4; x < 2 * w - 4; ++x) {
    EXPECT_NEAR(out[2 * w + x], 3.0 * ((x + 0.5) / 2 - 0.5) - 7.0, 1e-9) << x;
  }
}

TEST(Bicubic, BytesKeepAConstantAndRoundHalfAwayFromZero) {
  const int w = 9, h = 7, c = 3;
  std::vector<unsigned char> in(w * h * c), out(5 * 4 * c);
  for (size_t i = 0; i < in.size(); ++i) in[i] = static_cast<unsigned char>(40 + i % c);
  flow::BicubicResize(in.data(), w, h, c, 5, 4, 0.5, 0.5, out.data(), 1);
  for (size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], 40 + i % c) << i;
}

// The byte resize sums in float: within one byte of the double sums (imresize's), equal on at
// least 99 % of the bytes, shrinking (the pyramid's ½, and ¼) and enlarging, along either axis
// first, on smooth data (descriptor-like: neighbours correlated) and on noise.
TEST(Bicubic, FloatBytesAreWithinAByteOfTheDoubleSums) {
  struct Case {
    int w, h, c, ow, oh;
    double sx, sy;
  };
  const Case cases[] = {{37, 23, 128, 19, 12, 0.5, 0.5},
                        {64, 48, 3, 16, 12, 0.25, 0.25},
                        {30, 20, 3, 15, 40, 0.5, 2.0},
                        {21, 17, 128, 42, 34, 2.0, 2.0},
                        {40, 30, 1, 20, 30, 0.5, 1.0}};
  std::mt19937 rng(3);
  for (const Case& k : cases) {
    for (bool smooth : {true, false}) {
      std::vector<unsigned char> in(static_cast<size_t>(k.w) * k.h * k.c);
      std::uniform_int_distribution<int> byte(0, 255), step(-6, 6);
      for (size_t i = 0; i < in.size(); ++i) {
        const size_t left = i >= static_cast<size_t>(k.c) ? i - k.c : i;
        in[i] = static_cast<unsigned char>(
            smooth && i != left ? std::clamp(in[left] + step(rng), 0, 255) : byte(rng));
      }
      std::vector<unsigned char> fast(static_cast<size_t>(k.ow) * k.oh * k.c), exact(fast.size());
      flow::BicubicResize(in.data(), k.w, k.h, k.c, k.ow, k.oh, k.sx, k.sy, fast.data(), 2);
      flow::internal::BicubicResizeExact(in.data(), k.w, k.h, k.c, k.ow, k.oh, k.sx, k.sy,
                                         exact.data(), 2);
      const testing::ByteAgreement a =
          testing::CompareBytes(fast.data(), exact.data(), fast.size());
      std::printf("bicubic %dx%dx%d -> %dx%d, %s: %zu bytes of %zu differ, by at most %d\n", k.w,
                  k.h, k.c, k.ow, k.oh, smooth ? "smooth" : "noise", a.differing, fast.size(),
                  a.max_difference);
      EXPECT_LE(a.max_difference, 1) << k.w << "x" << k.h << "x" << k.c << " " << smooth;
      EXPECT_GE(a.equal_share, 0.99) << k.w << "x" << k.h << "x" << k.c << " " << smooth;
    }
  }
}

}  // namespace
}  // namespace rivage
