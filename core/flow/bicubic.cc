#include "core/flow/bicubic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/flow/parallel.h"
#include "core/util/error.h"
#include "core/util/simd.h"

namespace rivage::flow {
namespace {

double Cubic(double x) {
  const double a = std::fabs(x), a2 = a * a, a3 = a2 * a;
  if (a <= 1) return 1.5 * a3 - 2.5 * a2 + 1;
  if (a <= 2) return -0.5 * a3 + 2.5 * a2 - 4 * a + 2;
  return 0;
}

inline uint8_t RoundByte(double v) {
  if (!(v > 0)) return 0;
  if (v >= 255) return 255;
  return static_cast<uint8_t>(std::floor(v + 0.5));
}
inline double RoundValue(double v) { return v; }

// acc[i] += w · src[i]: a pass along y adds a whole input row per tap (a loop of its own, so
// the compiler vectorises it; no FMA, so the same sums as one value at a time). Passes over
// doubles are the only ones on this path (bytes have theirs).
RIVAGE_CLONES_AVX2 void AddRow(const double* __restrict src, double w, size_t n,
                               double* __restrict acc) {
  for (size_t i = 0; i < n; ++i) acc[i] += w * src[i];
}

// One pass along y (dim 0) or x (dim 1) over `channels` values per pixel: each output value is
// the sum from 0, in tap order, of its non-zero taps' weight times input, in double.
template <typename T, typename Round>
void Pass(const T* in, int width, int height, int channels, bool along_y, const ResizeTaps& taps,
          int out_length, T* out, int threads, Round round) {
  const int ow = along_y ? width : out_length, oh = along_y ? out_length : height;
  const size_t n = static_cast<size_t>(ow) * channels;  // values per output row
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    std::vector<double> acc(n);
#pragma omp for schedule(static)
    for (int y = 0; y < oh; ++y) {
      std::fill(acc.begin(), acc.end(), 0.0);
      if (along_y) {
        for (int t = 0; t < taps.taps; ++t) {
          const size_t k = static_cast<size_t>(y) * taps.taps + t;
          if (taps.weight[k] != 0) AddRow(in + taps.index[k] * n, taps.weight[k], n, acc.data());
        }
      } else {
        const T* row = in + static_cast<size_t>(y) * width * channels;
        for (int x = 0; x < ow; ++x) {
          double* a = acc.data() + static_cast<size_t>(x) * channels;
          for (int t = 0; t < taps.taps; ++t) {
            const size_t k = static_cast<size_t>(x) * taps.taps + t;
            const double w = taps.weight[k];
            if (w == 0) continue;
            const T* src = row + static_cast<size_t>(taps.index[k]) * channels;
            for (int c = 0; c < channels; ++c) a[c] += w * static_cast<double>(src[c]);
          }
        }
      }
      T* dst = out + static_cast<size_t>(y) * n;
      for (size_t i = 0; i < n; ++i) dst[i] = static_cast<T>(round(acc[i]));
    }
  }
}

// One output row of a pass over bytes (the descriptor pyramid's resize, 128 values per pixel):
// Pass's operations, in its order, on raw pointers. Cloned for AVX2: the lanes run over the
// channels, no FMA, so the same bytes on every CPU.
RIVAGE_CLONES_AVX2 void ByteRow(const unsigned char* in, int width, int channels, bool along_y,
                                int taps, const double* weight, const int* index, int y, int ow,
                                double* acc, unsigned char* dst) {
  for (int x = 0; x < ow; ++x) {
    const int o = along_y ? y : x;
    for (int c = 0; c < channels; ++c) acc[c] = 0.0;
    for (int t = 0; t < taps; ++t) {
      const double w = weight[static_cast<size_t>(o) * taps + t];
      if (w == 0) continue;
      const int i = index[static_cast<size_t>(o) * taps + t];
      const unsigned char* src =
          in + (along_y ? static_cast<size_t>(i) * width + x : static_cast<size_t>(y) * width + i) *
                   static_cast<size_t>(channels);
      for (int c = 0; c < channels; ++c) acc[c] += w * static_cast<double>(src[c]);
    }
    unsigned char* d = dst + static_cast<size_t>(x) * channels;
    for (int c = 0; c < channels; ++c) d[c] = RoundByte(acc[c]);
  }
}

void Pass(const unsigned char* in, int width, int height, int channels, bool along_y,
          const ResizeTaps& taps, int out_length, unsigned char* out, int threads,
          uint8_t (*)(double)) {
  const int ow = along_y ? width : out_length, oh = along_y ? out_length : height;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int y = 0; y < oh; ++y) {
    std::vector<double> acc(static_cast<size_t>(channels));
    ByteRow(in, width, channels, along_y, taps.taps, taps.weight.data(), taps.index.data(), y, ow,
            acc.data(), out + static_cast<size_t>(y) * ow * channels);
  }
}

// WeightedBytes' loops, inlined into each clone: plain loops on unaliased pointers, which the
// compiler vectorises (bytes widened to floats, eight or four per register). Half away from
// zero and saturated is RoundByte's result for every float sum.
inline __attribute__((always_inline)) unsigned char RoundFloatByte(float v) {
  const int q = static_cast<int>(v + 0.5f);  // |v| < 2^31: bytes times normalised weights
  return static_cast<unsigned char>(q < 0 ? 0 : q > 255 ? 255 : q);
}
// Whether eight weights are symmetric (w[t] = w[7 − t], as at every output of scale ½) and
// multiples of 2⁻¹² below 1: then every product and partial sum with bytes is exact in float
// (below 2²⁴ units of 2⁻¹²), in any order.
inline bool IsDyadicSymmetric8(const float* w) {
  for (int t = 0; t < 8; ++t) {
    const float scaled = w[t] * 4096.0f;
    if (w[t] != w[7 - t] || scaled != std::trunc(scaled) || !(std::fabs(w[t]) < 1)) return false;
  }
  return true;
}

// Up to eight taps (the pyramid's ½ has eight) in one loop: summed in order (unused taps have
// weight 0, which adds +0), or kPaired, for IsDyadicSymmetric8 weights, with the mirrored
// bytes added first in integers (half the conversions and products; exact, so the same sums).
template <bool kPaired>
inline __attribute__((always_inline)) void Sum8(
    const unsigned char* __restrict s0, const unsigned char* __restrict s1,
    const unsigned char* __restrict s2, const unsigned char* __restrict s3,
    const unsigned char* __restrict s4, const unsigned char* __restrict s5,
    const unsigned char* __restrict s6, const unsigned char* __restrict s7, const float* w,
    size_t n, unsigned char* __restrict dst) {
  const float w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3], w4 = w[4], w5 = w[5], w6 = w[6],
              w7 = w[7];
  for (size_t i = 0; i < n; ++i) {
    if (kPaired) {
      const int p0 = s0[i] + s7[i], p1 = s1[i] + s6[i], p2 = s2[i] + s5[i], p3 = s3[i] + s4[i];
      dst[i] = RoundFloatByte(w0 * static_cast<float>(p0) + w1 * static_cast<float>(p1) +
                              w2 * static_cast<float>(p2) + w3 * static_cast<float>(p3));
    } else {
      dst[i] = RoundFloatByte(w0 * s0[i] + w1 * s1[i] + w2 * s2[i] + w3 * s3[i] + w4 * s4[i] +
                              w5 * s5[i] + w6 * s6[i] + w7 * s7[i]);
    }
  }
}
inline __attribute__((always_inline)) void WeightedBytesBody(const unsigned char* const* src,
                                                             const float* w, int n, size_t count,
                                                             unsigned char* dst) {
  if (n == 8 && IsDyadicSymmetric8(w)) {
    Sum8<true>(src[0], src[1], src[2], src[3], src[4], src[5], src[6], src[7], w, count, dst);
    return;
  }
  if (n <= 8) {
    const unsigned char* s[8];
    float w8[8];
    for (int t = 0; t < 8; ++t) {
      s[t] = src[t < n ? t : 0];
      w8[t] = t < n ? w[t] : 0.0f;
    }
    Sum8<false>(s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], w8, count, dst);
    return;
  }
  // More taps (scales below ½): the same sums, a tap at a time over a block.
  constexpr size_t kBlock = 512;
  float acc[kBlock];
  for (size_t i0 = 0; i0 < count; i0 += kBlock) {
    const size_t m = std::min(kBlock, count - i0);
    for (size_t i = 0; i < m; ++i) acc[i] = w[0] * src[0][i0 + i];
    for (int t = 1; t < n; ++t) {
      for (size_t i = 0; i < m; ++i) acc[i] += w[t] * src[t][i0 + i];
    }
    for (size_t i = 0; i < m; ++i) dst[i0 + i] = RoundFloatByte(acc[i]);
  }
}

template <typename T, typename Round>
void Resize(const T* in, int width, int height, int channels, int out_width, int out_height,
            double scale_x, double scale_y, T* out, int threads, Round round) {
  const ResizeTaps ty = BicubicTaps(height, out_height, scale_y);
  const ResizeTaps tx = BicubicTaps(width, out_width, scale_x);
  const bool y_first = scale_y <= scale_x;
  std::vector<T> mid(static_cast<size_t>(y_first ? width * out_height : out_width * height) *
                     channels);
  if (y_first) {
    Pass(in, width, height, channels, true, ty, out_height, mid.data(), threads, round);
    Pass(mid.data(), width, out_height, channels, false, tx, out_width, out, threads, round);
  } else {
    Pass(in, width, height, channels, false, tx, out_width, mid.data(), threads, round);
    Pass(mid.data(), out_width, height, channels, true, ty, out_height, out, threads, round);
  }
}

}  // namespace

ResizeTaps BicubicTaps(int in_length, int out_length, double scale) {
  const bool stretch = scale < 1;
  const double width = stretch ? 4.0 / scale : 4.0;
  ResizeTaps t;
  t.taps = static_cast<int>(std::ceil(width)) + 2;
  t.weight.resize(static_cast<size_t>(out_length) * t.taps);
  t.index.resize(t.weight.size());
  for (int o = 0; o < out_length; ++o) {
    // 1-based positions, as the documentation states them.
    const double u = (o + 1) / scale + 0.5 * (1 - 1 / scale);
    const double left = std::floor(u - width / 2);
    double sum = 0;
    for (int k = 0; k < t.taps; ++k) {
      const double at = left + k;
      const double w = stretch ? scale * Cubic(scale * (u - at)) : Cubic(u - at);
      t.weight[static_cast<size_t>(o) * t.taps + k] = w;
      sum += w;
      // Mirror into [0, n): ..., 1, 0, 0, 1, ..., n − 1, n − 1, n − 2, ...
      long m = (static_cast<long>(at) - 1) % (2L * in_length);
      if (m < 0) m += 2L * in_length;
      t.index[static_cast<size_t>(o) * t.taps + k] =
          static_cast<int>(m < in_length ? m : 2L * in_length - 1 - m);
    }
    for (int k = 0; k < t.taps; ++k) t.weight[static_cast<size_t>(o) * t.taps + k] /= sum;
  }
  return t;
}

FloatResizeTaps BicubicFloatTaps(int in_length, int out_length, double scale) {
  const ResizeTaps taps = BicubicTaps(in_length, out_length, scale);
  RIVAGE_CHECK(taps.taps <= kMaxResizeTaps, "bicubic resize: scale too small");
  FloatResizeTaps f;
  f.stride = taps.taps;
  f.count.assign(out_length, 0);
  f.weight.resize(taps.weight.size());
  f.index.resize(taps.weight.size());
  for (int o = 0; o < out_length; ++o) {
    for (int t = 0; t < taps.taps; ++t) {
      const size_t k = static_cast<size_t>(o) * taps.taps + t;
      if (taps.weight[k] == 0) continue;
      const size_t n = static_cast<size_t>(o) * taps.taps + f.count[o]++;
      f.weight[n] = static_cast<float>(taps.weight[k]);
      f.index[n] = taps.index[k];
    }
  }
  return f;
}

// Cloned for AVX2 and x86-64-v4, no fused multiply-adds (-ffp-contract=off): the same bytes
// on every CPU.
RIVAGE_CLONES_AVX512 void WeightedBytes(const unsigned char* const* src, const float* weight,
                                        int taps, size_t count, unsigned char* dst) {
  WeightedBytesBody(src, weight, taps, count, dst);
}

RIVAGE_CLONES_AVX512 void ResizeRowBytes(const unsigned char* row, int channels,
                                         const FloatResizeTaps& taps, int out_length,
                                         unsigned char* out) {
  const unsigned char* src[kMaxResizeTaps];
  for (int o = 0; o < out_length; ++o) {
    const size_t first = static_cast<size_t>(o) * taps.stride;
    for (int t = 0; t < taps.count[o]; ++t) {
      src[t] = row + static_cast<size_t>(taps.index[first + t]) * channels;
    }
    WeightedBytesBody(src, &taps.weight[first], taps.count[o], channels,
                      out + static_cast<size_t>(o) * channels);
  }
}

void BicubicResize(const unsigned char* in, int width, int height, int channels, int out_width,
                   int out_height, double scale_x, double scale_y, unsigned char* out,
                   int num_threads) {
  const int threads = internal::ResolveThreads(num_threads);
  const FloatResizeTaps ty = BicubicFloatTaps(height, out_height, scale_y);
  const FloatResizeTaps tx = BicubicFloatTaps(width, out_width, scale_x);
  const size_t row = static_cast<size_t>(width) * channels;
  const size_t out_row = static_cast<size_t>(out_width) * channels;
  // Along y into a row, then along x (no intermediate image); or along x first (imresize's
  // order: the smaller scale first).
  const auto along_y = [&](const unsigned char* src, size_t src_row, int y, unsigned char* dst) {
    const unsigned char* rows[kMaxResizeTaps];
    const size_t first = static_cast<size_t>(y) * ty.stride;
    for (int t = 0; t < ty.count[y]; ++t) rows[t] = src + ty.index[first + t] * src_row;
    WeightedBytes(rows, &ty.weight[first], ty.count[y], src_row, dst);
  };
  if (scale_y <= scale_x) {
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
      std::vector<unsigned char> mid(row);
#pragma omp for schedule(static)
      for (int y = 0; y < out_height; ++y) {
        along_y(in, row, y, mid.data());
        ResizeRowBytes(mid.data(), channels, tx, out_width, out + y * out_row);
      }
    }
  } else {
    std::vector<unsigned char> mid(out_row * height);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
#pragma omp for schedule(static)
      for (int y = 0; y < height; ++y) {
        ResizeRowBytes(in + y * row, channels, tx, out_width, mid.data() + y * out_row);
      }
#pragma omp for schedule(static)
      for (int y = 0; y < out_height; ++y) along_y(mid.data(), out_row, y, out + y * out_row);
    }
  }
}

namespace internal {

void BicubicResizeExact(const unsigned char* in, int width, int height, int channels, int out_width,
                        int out_height, double scale_x, double scale_y, unsigned char* out,
                        int num_threads) {
  Resize(in, width, height, channels, out_width, out_height, scale_x, scale_y, out,
         ResolveThreads(num_threads), RoundByte);
}

}  // namespace internal

void BicubicResize(const double* in, int width, int height, int out_width, int out_height,
                   double scale_x, double scale_y, double* out) {
  Resize(in, width, height, 1, out_width, out_height, scale_x, scale_y, out, 1, RoundValue);
}

}  // namespace rivage::flow
