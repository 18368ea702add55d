#include "core/flow/bicubic.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/flow/parallel.h"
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

// One pass along y (dim 0) or x (dim 1) over `channels` values per pixel.
template <typename T, typename Round>
void Pass(const T* in, int width, int height, int channels, bool along_y, const ResizeTaps& taps,
          int out_length, T* out, int threads, Round round) {
  const int ow = along_y ? width : out_length, oh = along_y ? out_length : height;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int y = 0; y < oh; ++y) {
    std::vector<double> acc(static_cast<size_t>(channels));
    for (int x = 0; x < ow; ++x) {
      const int o = along_y ? y : x;
      std::fill(acc.begin(), acc.end(), 0.0);
      for (int t = 0; t < taps.taps; ++t) {
        const double w = taps.weight[static_cast<size_t>(o) * taps.taps + t];
        if (w == 0) continue;
        const int i = taps.index[static_cast<size_t>(o) * taps.taps + t];
        const T* src = in + (along_y ? static_cast<size_t>(i) * width + x
                                     : static_cast<size_t>(y) * width + i) *
                                static_cast<size_t>(channels);
        for (int c = 0; c < channels; ++c) acc[c] += w * static_cast<double>(src[c]);
      }
      T* dst = out + (static_cast<size_t>(y) * ow + x) * channels;
      for (int c = 0; c < channels; ++c) dst[c] = static_cast<T>(round(acc[c]));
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

void BicubicResize(const unsigned char* in, int width, int height, int channels, int out_width,
                   int out_height, double scale_x, double scale_y, unsigned char* out,
                   int num_threads) {
  Resize(in, width, height, channels, out_width, out_height, scale_x, scale_y, out,
         internal::ResolveThreads(num_threads), RoundByte);
}

void BicubicResize(const double* in, int width, int height, int out_width, int out_height,
                   double scale_x, double scale_y, double* out) {
  Resize(in, width, height, 1, out_width, out_height, scale_x, scale_y, out, 1, RoundValue);
}

}  // namespace rivage::flow
