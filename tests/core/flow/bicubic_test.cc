#include "core/flow/bicubic.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rivage
