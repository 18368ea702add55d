#include "core/flow/dense_sift.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "core/flow/bicubic.h"
#include "core/flow/bp_kernels.h"
#include "core/flow/parallel.h"
#include "core/flow/row_cache.h"
#include "core/util/error.h"
#include "core/util/simd.h"

namespace rivage::flow {
namespace {

constexpr int kBins = 8;
constexpr int kCells = 4;
constexpr int kMaxCell = 16;  // DenseSiftOptions::Check

void CheckInput(const cv::Mat& image, const DenseSiftOptions& options) {
  options.Check();
  RIVAGE_CHECK(!image.empty(), "dense SIFT: empty image");
  RIVAGE_CHECK(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3),
               "dense SIFT: expects an 8-bit gray or BGR image");
}

// The release's pre-blur (the demo's imfilter on uint8): in double, per channel, rounded half
// away from zero. Shared by both versions of the descriptor: OpenCV's filter is vectorised, and
// a float blur would move bytes of the blurred image by one at half-way values.
cv::Mat BlurRelease(const cv::Mat& image, const DenseSiftOptions& options) {
  if (options.blur_sigma <= 0) return image;
  const cv::Mat k = cv::getGaussianKernel(options.blur_size, options.blur_sigma, CV_64F);
  const int margin = options.blur_size / 2;
  cv::Mat src(image.size(), image.type());
  // In strips of rows, each converted to double with `margin` rows of the image around it
  // (replicated only beyond the image's top and bottom, as for the whole image): the same sums
  // as one pass over the whole image, whose filter computes each row from its neighbours
  // alone (register's outputs are cmp-identical), without a double copy of the image (8 MB of
  // fresh pages per image at 704x480).
  constexpr int kStrip = 64;
  cv::Mat f, g;
  const int values = image.cols * image.channels();
  for (int y0 = 0; y0 < image.rows; y0 += kStrip) {
    const int y1 = std::min(image.rows, y0 + kStrip);
    const int m0 = std::max(0, y0 - margin), m1 = std::min(image.rows, y1 + margin);
    image.rowRange(m0, m1).convertTo(f, CV_64F);
    cv::sepFilter2D(f, g, CV_64F, k, k, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    for (int y = y0; y < y1; ++y) {
      const double* in = g.ptr<double>(y - m0);
      uint8_t* out = src.ptr<uint8_t>(y);
      for (int i = 0; i < values; ++i) {
        out[i] = static_cast<uint8_t>(std::min(255.0, std::floor(in[i] + 0.5)));
      }
    }
  }
  return src;
}

// Eight floats: the 8 orientation bands of one pixel (GCC/Clang generic vectors: one AVX2
// register, two SSE2 ones, whatever the target has elsewhere).
typedef float V8 __attribute__((vector_size(8 * sizeof(float))));
// The same, at any float's address (one unaligned load or store).
typedef float V8U __attribute__((vector_size(8 * sizeof(float)), aligned(4), may_alias));
typedef int VI8 __attribute__((vector_size(8 * sizeof(int))));
typedef int16_t VS8 __attribute__((vector_size(8 * sizeof(int16_t))));
typedef uint8_t VB8 __attribute__((vector_size(8), aligned(1), may_alias));
inline const V8U& At8(const float* p) { return *reinterpret_cast<const V8U*>(p); }
inline V8U& At8(float* p) { return *reinterpret_cast<V8U*>(p); }

using internal::RowCache;

// Channel ch's gradient magnitude at x in the release's double arithmetic (as
// internal::ReleaseDenseSiftExact computes it).
double ReleaseMagnitude(const uint8_t* padded, const uint8_t* const* rows, int x, int nc, int ch) {
  const double tap[5] = {1.0 / 12, -8.0 / 12, 0.0 / 12, 8.0 / 12, -1.0 / 12};
  double dx = 0, dy = 0;
  for (int t = 0; t < 5; ++t) dx += padded[(x + t) * nc + ch] / 255.0 * tap[t];
  for (int t = 0; t < 5; ++t) dy += rows[t][x * nc + ch] / 255.0 * tap[t];
  return std::sqrt(dx * dx + dy * dy);
}

// The bands of one row of the (blurred) image, then pooled along x by the release's cell
// filter, into pooled_x (8 floats per pixel). `padded` holds the row with two pixels replicated
// on each side, rows[t] the rows y − 2 … y + 2 (clamped). The derivative is taken on the bytes
// in integers (exact: (v₋₂ − 8v₋₁ + 8v₁ − v₂), the release's taps times 12 · 255), so picking
// the strongest channel compares exact squared magnitudes; the bands are
// max(0, ĝ·(cos θ_k, sin θ_k))⁹ · |g| by multiplications instead of pow.
RIVAGE_CLONES_AVX512 void ReleaseBandRow(const uint8_t* padded, const uint8_t* const* rows, int w,
                                         int nc, int cs, const float* cosk, const float* sink,
                                         float* band, float* pooled_x) {
  const V8 c = At8(cosk), s = At8(sink);
  const float unit = 1.0f / (12 * 255);
  for (int x = 0; x < w; ++x) {
    // Channels in RGB order (the release reads RGB; OpenCV gives BGR).
    int dx[3], dy[3], m2[3], best = 0, pick = 0;
    for (int ci = 0; ci < nc; ++ci) {
      const int ch = nc == 3 ? 2 - ci : ci;
      const uint8_t* p = padded + (x + 2) * nc + ch;
      const int i = x * nc + ch;
      dx[ci] = p[-2 * nc] - 8 * p[-nc] + 8 * p[nc] - p[2 * nc];
      dy[ci] = rows[0][i] - 8 * rows[1][i] + 8 * rows[3][i] - rows[4][i];
      m2[ci] = dx[ci] * dx[ci] + dy[ci] * dy[ci];
      if (m2[ci] > best) {
        best = m2[ci];
        pick = ci;
      }
    }
    // The release keeps the first channel of the largest double magnitude, whose order is the
    // exact one but for equal squared magnitudes: there its rounding decides, which matters
    // where the tied gradients differ (common where they are small).
    bool differ = false;
    for (int ci = pick + 1; ci < nc; ++ci) {
      differ |= m2[ci] == best && (dx[ci] != dx[pick] || dy[ci] != dy[pick]);
    }
    if (differ) {
      double top = -1;
      for (int ci = 0; ci < nc; ++ci) {
        if (m2[ci] != best) continue;
        const double mag = ReleaseMagnitude(padded, rows, x, nc, nc == 3 ? 2 - ci : ci);
        if (mag > top) {
          top = mag;
          pick = ci;
        }
      }
    }
    const int gx = dx[pick], gy = dy[pick];
    V8 b = {};
    if (best > 0) {
      const float r = std::sqrt(static_cast<float>(best));
      const V8 t0 = (static_cast<float>(gx) / r) * c + (static_cast<float>(gy) / r) * s;
      const V8 t = t0 > 0 ? t0 : V8{};
      const V8 t2 = t * t, t4 = t2 * t2, t8 = t4 * t4;
      b = t8 * t * (r * unit);
    }
    At8(band + static_cast<size_t>(x) * kBins) = b;
  }
  // 0.25 at −cell, then 1 at −cell + 2 … +1 (clamped), in the release's order.
  for (int x = 0; x < w; ++x) {
    V8 acc = At8(band + static_cast<size_t>(std::max(x - cs, 0)) * kBins) * 0.25f;
    for (int o = 2 - cs; o <= 1; ++o) {
      acc += At8(band + static_cast<size_t>(std::clamp(x + o, 0, w - 1)) * kBins);
    }
    At8(pooled_x + static_cast<size_t>(x) * kBins) = acc;
  }
}

// The cell filter along y on whole rows: out = 0.25 · in[0] + in[1] + … + in[n − 1], a tap at
// a time over the row (which stays in cache), so the loops vectorise.
RIVAGE_CLONES_AVX512 void ReleasePoolRow(const float* const* in, int n, size_t count, float* out) {
  for (size_t i = 0; i < count; ++i) out[i] = in[0][i] * 0.25f;
  for (int t = 1; t < n; ++t) {
    const float* s = in[t];
    for (size_t i = 0; i < count; ++i) out[i] += s[i];
  }
}

// One row of descriptors: element (j·4 + i)·8 + b of pixel x is pooled row j's band b at
// clamp(x + (i − 1)·cell), then v / (‖v‖₂ + 0.01) · 255 truncated to bytes.
RIVAGE_CLONES_AVX512 void ReleaseDescribeRow(const float* const* pooled, int w, int cs,
                                             uint8_t* out) {
  for (int x = 0; x < w; ++x) {
    V8 v[kCells * kCells];
    V8 n2 = {};
    for (int j = 0; j < kCells; ++j) {
      for (int i = 0; i < kCells; ++i) {
        const int cx = std::clamp(x + (i - 1) * cs, 0, w - 1);
        const V8 e = At8(pooled[j] + static_cast<size_t>(cx) * kBins);
        v[j * kCells + i] = e;
        n2 += e * e;
      }
    }
    float norm2 = 0;
    for (int b = 0; b < kBins; ++b) norm2 += n2[b];
    const float scale = 255.0f / (std::sqrt(norm2) + 0.01f);
    uint8_t* o = out + static_cast<size_t>(x) * SiftImage::kDims;
    for (int k = 0; k < kCells * kCells; ++k) {
      V8 q = v[k] * scale;
      q = q < 255.0f ? q : V8{} + 255.0f;
      // Truncated to int, then narrowed (through 16 bits: packs, not lane by lane).
      const VS8 q16 = __builtin_convertvector(__builtin_convertvector(q, VI8), VS8);
      *reinterpret_cast<VB8*>(o + k * kBins) = __builtin_convertvector(q16, VB8);
    }
  }
}

}  // namespace

// The release's descriptor in float: internal::ReleaseDenseSiftExact's definition (below), within
// one byte of it (dense_sift_test.cc measures how often it differs).
ReleaseSiftRows::ReleaseSiftRows(const cv::Mat& image, const DenseSiftOptions& options)
    : cell_size_(options.cell_size) {
  CheckInput(image, options);
  RIVAGE_CHECK(options.descriptor == SiftDescriptor::kRelease,
               "dense SIFT: rows on demand are the release's descriptor's");
  blurred_ = BlurRelease(image, options);
  for (int k = 0; k < kBins; ++k) {
    cosk_[k] = static_cast<float>(std::cos(2 * CV_PI / kBins * k));
    sink_[k] = static_cast<float>(std::sin(2 * CV_PI / kBins * k));
  }
}

SiftImage ReleaseSiftRows::DescribeAll(int num_threads) const {
  const int threads = internal::ResolveThreads(num_threads);
  SiftImage sift;
  sift.width = width();
  sift.height = height();
  sift.data.resize(static_cast<size_t>(width()) * height() * SiftImage::kDims);
  // Each chunk walks down rows of its own. On the pool, not OpenMP: this runs on every core
  // just before the finest level's BP, where OpenMP's idle threads, spinning for milliseconds
  // after the region, took 3 % of a 320x240 registration's CPU from the pool's.
  const int chunks = std::min(threads, height());
  internal::ParallelFor(chunks, [&](int t) {
    Cursor cursor(*this);
    for (int y = height() * t / chunks; y < height() * (t + 1) / chunks; ++y) {
      cursor.Describe(y, sift.at(0, y));
    }
  });
  return sift;
}

// Bands pooled along x, then along y, as rows in small caches, then the descriptors: a pooled
// row reads cell + 2 rows pooled along x, a descriptor row reads 4 pooled rows across
// 3·cell + 1.
ReleaseSiftRows::Cursor::Cursor(const ReleaseSiftRows& rows)
    : rows_(rows),
      padded_(static_cast<size_t>(rows.width() + 4) * rows.blurred_.channels()),
      band_(static_cast<size_t>(rows.width()) * kBins),
      pooled_x_(rows.cell_size_ + 3, band_.size()),
      pooled_(3 * rows.cell_size_ + 2, band_.size()) {}

void ReleaseSiftRows::Cursor::Describe(int y, uint8_t* out) {
  const cv::Mat& src = rows_.blurred_;
  const int w = src.cols, h = src.rows, nc = src.channels(), cs = rows_.cell_size_;
  const size_t row = band_.size();
  const auto pool_x = [&](int r, float* dst) {
    const uint8_t* rows[5];
    for (int t = 0; t < 5; ++t) rows[t] = src.ptr<uint8_t>(std::clamp(r + t - 2, 0, h - 1));
    for (int x = -2; x < w + 2; ++x) {
      std::memcpy(&padded_[static_cast<size_t>(x + 2) * nc],
                  rows[2] + static_cast<size_t>(std::clamp(x, 0, w - 1)) * nc, nc);
    }
    ReleaseBandRow(padded_.data(), rows, w, nc, cs, rows_.cosk_, rows_.sink_, band_.data(), dst);
  };
  const auto pool_y = [&](int r, float* dst) {
    const float* in[kMaxCell + 1];
    in[0] = pooled_x_.Get(std::max(r - cs, 0), pool_x);
    for (int o = 2 - cs; o <= 1; ++o) {
      in[o - 1 + cs] = pooled_x_.Get(std::clamp(r + o, 0, h - 1), pool_x);
    }
    ReleasePoolRow(in, cs + 1, row, dst);
  };
  const float* rows[kCells];
  for (int j = 0; j < kCells; ++j) {
    rows[j] = pooled_.Get(std::clamp(y + (j - 1) * cs, 0, h - 1), pool_y);
  }
  ReleaseDescribeRow(rows, w, cs, out);
}

namespace internal {

// The release's descriptor (SiftDescriptor::kRelease) as the release computes it: the gradient
// of the colour channel with the largest magnitude (5-tap derivative (1, −8, 0, 8, −1) / 12 on
// the image scaled to [0, 1]), 8 orientation bands max(0, cos(θ − θ_k))⁹ · magnitude, pooled by
// the release's cell filter (taps 0.25 at −cell and 1 at −cell+2 … +1 along each axis),
// sampled at offsets −cell, 0, cell, 2·cell, then v / (‖v‖₂ + 0.01) · 255 truncated to bytes.
// In double, in the release's order of operations.
SiftImage ReleaseDenseSiftExact(const cv::Mat& image, const DenseSiftOptions& options,
                                int num_threads) {
  CheckInput(image, options);
  const int threads = ResolveThreads(num_threads);
  const cv::Mat src = BlurRelease(image, options);
  const int w = src.cols, h = src.rows, nc = src.channels();
  const size_t pixels = static_cast<size_t>(w) * h;
  // Orientation bands, pixel-interleaved (8 per pixel).
  std::vector<double> band(pixels * kBins);
  const double tap[5] = {1.0 / 12, -8.0 / 12, 0.0 / 12, 8.0 / 12, -1.0 / 12};
  double cosk[kBins], sink[kBins];
  for (int k = 0; k < kBins; ++k) {
    cosk[k] = std::cos(2 * CV_PI / kBins * k);
    sink[k] = std::sin(2 * CV_PI / kBins * k);
  }
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int y = 0; y < h; ++y) {
    const uint8_t* rows[5];
    for (int t = 0; t < 5; ++t) rows[t] = src.ptr<uint8_t>(std::clamp(y + t - 2, 0, h - 1));
    for (int x = 0; x < w; ++x) {
      double best = 0, gx = 0, gy = 0;
      // Channels in RGB order (the release reads RGB; OpenCV gives BGR): ties keep the first.
      for (int ci = 0; ci < nc; ++ci) {
        const int c = nc == 3 ? 2 - ci : ci;
        double dx = 0, dy = 0;
        for (int t = 0; t < 5; ++t) {
          dx += rows[2][std::clamp(x + t - 2, 0, w - 1) * nc + c] / 255.0 * tap[t];
        }
        for (int t = 0; t < 5; ++t) dy += rows[t][x * nc + c] / 255.0 * tap[t];
        const double mag = std::sqrt(dx * dx + dy * dy);
        if (ci == 0 ? mag != 0 : mag > best) {
          gx = dx / mag;
          gy = dy / mag;
        }
        if (ci == 0 || mag > best) best = mag;
      }
      double* b = band.data() + (static_cast<size_t>(y) * w + x) * kBins;
      for (int k = 0; k < kBins; ++k) {
        // pow(±0, 9) is ±0: the bands facing away from the gradient (about half) skip pow,
        // with the same bits.
        const double t = std::max(gx * cosk[k] + gy * sink[k], 0.0);
        b[k] = (t > 0 ? std::pow(t, 9) : t) * best;
      }
    }
  }
  // The cell filter along x, then along y.
  const int cs = options.cell_size;
  std::vector<std::pair<int, double>> cell = {{-cs, 0.25}};
  for (int o = 2 - cs; o <= 1; ++o) cell.emplace_back(o, 1.0);
  std::vector<double> pooled_x(band.size()), pooled(band.size());
  auto pool = [&](const std::vector<double>& in, std::vector<double>* out, bool along_y) {
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double acc[kBins] = {};
        for (const auto& [o, weight] : cell) {
          const int sx = along_y ? x : std::clamp(x + o, 0, w - 1);
          const int sy = along_y ? std::clamp(y + o, 0, h - 1) : y;
          const double* s = in.data() + (static_cast<size_t>(sy) * w + sx) * kBins;
          for (int k = 0; k < kBins; ++k) acc[k] += s[k] * weight;
        }
        std::copy(acc, acc + kBins, out->data() + (static_cast<size_t>(y) * w + x) * kBins);
      }
    }
  };
  pool(band, &pooled_x, false);
  pool(pooled_x, &pooled, true);

  SiftImage sift;
  sift.width = w;
  sift.height = h;
  sift.data.resize(pixels * SiftImage::kDims);
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int y = 0; y < h; ++y) {
    double v[SiftImage::kDims];
    for (int x = 0; x < w; ++x) {
      int k = 0;
      for (int j = -1; j <= 2; ++j) {
        const int cy = std::clamp(y + j * cs, 0, h - 1);
        for (int i = -1; i <= 2; ++i) {
          const int cx = std::clamp(x + i * cs, 0, w - 1);
          const double* s = pooled.data() + (static_cast<size_t>(cy) * w + cx) * kBins;
          for (int b = 0; b < kBins; ++b) v[k++] = s[b];
        }
      }
      double norm2 = 0;
      for (double e : v) norm2 += e * e;
      const double scale = std::sqrt(norm2) + 0.01;
      uint8_t* out = sift.at(x, y);
      for (int d = 0; d < SiftImage::kDims; ++d) {
        out[d] = static_cast<uint8_t>(std::min(v[d] / scale * 255, 255.0));
      }
    }
  }
  return sift;
}

}  // namespace internal

void DenseSiftOptions::Check() const {
  RIVAGE_CHECK(cell_size >= 1 && cell_size <= kMaxCell, "dense SIFT: cell_size must be in [1, 16]");
  RIVAGE_CHECK(blur_sigma >= 0, "dense SIFT: blur_sigma must be >= 0");
  RIVAGE_CHECK(blur_sigma == 0 || (blur_size >= 1 && blur_size % 2 == 1),
               "dense SIFT: blur_size must be odd");
  RIVAGE_CHECK(norm_floor > 0, "dense SIFT: norm_floor must be > 0");
}

SiftImage ComputeDenseSift(const cv::Mat& image, const DenseSiftOptions& options, int num_threads) {
  CheckInput(image, options);
  const int threads = internal::ResolveThreads(num_threads);
  if (options.descriptor == SiftDescriptor::kRelease)
    return ReleaseSiftRows(image, options).DescribeAll(threads);
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image;
  }
  cv::Mat f;
  gray.convertTo(f, CV_32F, 1.0 / 255.0);
  if (options.blur_sigma > 0) {
    cv::GaussianBlur(f, f, cv::Size(options.blur_size, options.blur_size), options.blur_sigma,
                     options.blur_sigma, cv::BORDER_REPLICATE);
  }
  const int w = f.cols, h = f.rows;

  // Gradient orientation, soft-assigned to the two nearest of 8 bins, one plane per bin.
  std::vector<cv::Mat> planes(kBins);
  for (auto& p : planes) p = cv::Mat::zeros(h, w, CV_32F);
  const float bin_scale = kBins / (2.0f * static_cast<float>(CV_PI));
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int y = 0; y < h; ++y) {
    const float* up = f.ptr<float>(std::max(y - 1, 0));
    const float* row = f.ptr<float>(y);
    const float* down = f.ptr<float>(std::min(y + 1, h - 1));
    float* out[kBins];
    for (int b = 0; b < kBins; ++b) out[b] = planes[b].ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const float gx = 0.5f * (row[std::min(x + 1, w - 1)] - row[std::max(x - 1, 0)]);
      const float gy = 0.5f * (down[x] - up[x]);
      const float mag = std::sqrt(gx * gx + gy * gy);
      if (mag == 0.0f) continue;
      float angle = std::atan2(gy, gx);
      if (angle < 0) angle += 2.0f * static_cast<float>(CV_PI);
      const float bin = angle * bin_scale;
      int b0 = static_cast<int>(bin);
      const float frac = bin - static_cast<float>(b0);
      b0 %= kBins;
      out[b0][x] += mag * (1.0f - frac);
      out[(b0 + 1) % kBins][x] += mag * frac;
    }
  }

  // Cell pooling with a triangular (bilinear) spatial weight of width 2·cell − 1, so a
  // gradient is shared between the two nearest cells as in SIFT.
  const int cs = options.cell_size;
  cv::Mat kernel(2 * cs - 1, 1, CV_32F);
  for (int i = 0; i < 2 * cs - 1; ++i)
    kernel.at<float>(i) = static_cast<float>(cs - std::abs(i - (cs - 1))) / (cs * cs);
  for (auto& p : planes)
    cv::sepFilter2D(p, p, CV_32F, kernel, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  // Cell centres at offsets round((i − 1.5)·cell): −4, −1, 2, 5 for cell 3.
  int offset[kCells];
  for (int i = 0; i < kCells; ++i) offset[i] = static_cast<int>(std::floor((i - 1.5) * cs + 0.5));

  SiftImage sift;
  sift.width = w;
  sift.height = h;
  sift.data.resize(static_cast<size_t>(w) * h * SiftImage::kDims);
  const bp_kernels::Kernels& kernels = bp_kernels::BestKernels();
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int y = 0; y < h; ++y) {
    bp_kernels::DescribeArgs args;
    for (int j = 0; j < kCells; ++j) {
      const int cy = std::clamp(y + offset[j], 0, h - 1);
      for (int b = 0; b < kBins; ++b) args.rows[j][b] = planes[b].ptr<float>(cy);
      args.offset[j] = offset[j];
    }
    args.width = w;
    args.norm_floor = options.norm_floor;
    args.out = sift.at(0, y);
    kernels.describe_row(args);
  }
  return sift;
}

namespace {

// One output row of DownsampleSift: the vertical pass on the rows around 2y into `col`, then
// the horizontal taps around 2x, each tap sum in one register. Cloned for AVX2 (8 floats per
// vector instead of 4): the same multiplies and adds per element, in the same order, no FMA,
// so the same bytes on every CPU.
RIVAGE_CLONES_AVX2 void DownsampleRow(const SiftImage& in, const float* k, int y, float* col,
                                      SiftImage* out) {
  constexpr int kD = SiftImage::kDims;
  const size_t values = static_cast<size_t>(in.width) * kD;
  const uint8_t* src[5];
  for (int t = -2; t <= 2; ++t) src[t + 2] = in.at(0, std::clamp(2 * y + t, 0, in.height - 1));
  // The five taps in one pass, added in tap order (as five passes over `col` would).
  for (size_t i = 0; i < values; ++i) {
    float v = 0.0f;
    for (int t = 0; t < 5; ++t) v += k[t] * src[t][i];
    col[i] = v;
  }
  for (int x = 0; x < out->width; ++x) {
    const float* c[5];
    for (int t = -2; t <= 2; ++t) {
      c[t + 2] = col + static_cast<size_t>(std::clamp(2 * x + t, 0, in.width - 1)) * kD;
    }
    uint8_t* o = out->at(x, y);
    for (int d = 0; d < kD; ++d) {
      float acc = 0.0f;
      for (int t = 0; t < 5; ++t) acc += k[t] * c[t][d];
      o[d] = static_cast<uint8_t>(std::min(255.0f, acc + 0.5f));
    }
  }
}

// One row of the release's Gaussian on descriptors, as the release computes it
// (internal::DownsampleSiftReleaseExact): the five rows around y into `col`, then the five
// columns around each x, each sum from 0 in tap order (the same double operations as the
// release's two filter passes), rounded to bytes. Cloned for AVX2: the lanes run over the
// 128 descriptor values, no FMA, so the same bytes on every CPU.
RIVAGE_CLONES_AVX2 void SmoothRowRelease(const SiftImage& in, const double* g, int y, double* col,
                                         uint8_t* out) {
  constexpr int kD = SiftImage::kDims;
  const int w = in.width, h = in.height;
  const size_t values = static_cast<size_t>(w) * kD;
  const uint8_t* src[5];
  for (int t = 0; t < 5; ++t) src[t] = in.at(0, std::clamp(y + t - 2, 0, h - 1));
  for (size_t i = 0; i < values; ++i) {
    double v = 0.0;
    for (int t = 0; t < 5; ++t) v += g[t] * src[t][i];
    col[i] = v;
  }
  for (int x = 0; x < w; ++x) {
    const double* c[5];
    for (int t = 0; t < 5; ++t)
      c[t] = col + static_cast<size_t>(std::clamp(x + t - 2, 0, w - 1)) * kD;
    uint8_t* o = out + static_cast<size_t>(x) * kD;
    for (int d = 0; d < kD; ++d) {
      double acc = 0.0;
      for (int t = 0; t < 5; ++t) acc += g[t] * c[t][d];
      o[d] = static_cast<uint8_t>(std::min(255.0, std::floor(acc + 0.5)));
    }
  }
}

// The same row in float (DownsampleSiftRelease), the symmetric taps paired (g₋₂ = g₂,
// g₋₁ = g₁): within one byte of SmoothRowRelease, equal but at near-half sums. Plain loops on
// unaliased pointers, which the compiler vectorises.
inline __attribute__((always_inline)) void SmoothColumns(
    const uint8_t* __restrict s0, const uint8_t* __restrict s1, const uint8_t* __restrict s2,
    const uint8_t* __restrict s3, const uint8_t* __restrict s4, const float* g, size_t n,
    float* __restrict col) {
  const float g0 = g[0], g1 = g[1], g2 = g[2];
  for (size_t i = 0; i < n; ++i) {
    const int p0 = s0[i] + s4[i], p1 = s1[i] + s3[i];  // exact in integers
    col[i] =
        g0 * static_cast<float>(p0) + g1 * static_cast<float>(p1) + g2 * static_cast<float>(s2[i]);
  }
}
inline __attribute__((always_inline)) void SmoothPixel(
    const float* __restrict c0, const float* __restrict c1, const float* __restrict c2,
    const float* __restrict c3, const float* __restrict c4, const float* g, uint8_t* __restrict o) {
  const float g0 = g[0], g1 = g[1], g2 = g[2];
  for (int d = 0; d < SiftImage::kDims; ++d) {
    const float v = g0 * (c0[d] + c4[d]) + g1 * (c1[d] + c3[d]) + g2 * c2[d] + 0.5f;
    o[d] = static_cast<uint8_t>(static_cast<int>(v < 255.0f ? v : 255.0f));
  }
}
// Pixel p's (clamped) column sums of the five rows at src.
inline __attribute__((always_inline)) void SmoothColumnsAt(const uint8_t* const* src,
                                                           const float* g, int w, int p,
                                                           float* col) {
  const size_t at = static_cast<size_t>(std::clamp(p, 0, w - 1)) * SiftImage::kDims;
  SmoothColumns(src[0] + at, src[1] + at, src[2] + at, src[3] + at, src[4] + at, g,
                SiftImage::kDims, col);
}
// One smoothed row from the five descriptor rows around it (clamped), each w pixels.
RIVAGE_CLONES_AVX512 void SmoothRowReleaseFast(const uint8_t* const* src, int w, const float* g,
                                               uint8_t* out) {
  constexpr int kD = SiftImage::kDims;
  // The column sums of pixels x − 2 … x + 2 (clamped) in a ring of five, so they stay in L1.
  float ring[5][kD];
  for (int p = -2; p < 2; ++p) SmoothColumnsAt(src, g, w, p, ring[(p + 5) % 5]);
  for (int x = 0; x < w; ++x) {
    SmoothColumnsAt(src, g, w, x + 2, ring[(x + 2) % 5]);
    SmoothPixel(ring[(x + 3) % 5], ring[(x + 4) % 5], ring[x % 5], ring[(x + 1) % 5],
                ring[(x + 2) % 5], g, out + static_cast<size_t>(x) * kD);
  }
}

// The release's 5-tap Gaussian (σ = 0.67), normalised.
void ReleaseGaussian(double g[5]) {
  double sum = 0;
  for (int i = -2; i <= 2; ++i) sum += (g[i + 2] = std::exp(-(i * i) / (2 * 0.67 * 0.67)));
  for (int i = 0; i < 5; ++i) g[i] /= sum;
}

}  // namespace

SiftImage DownsampleSift(const SiftImage& in, int num_threads) {
  RIVAGE_CHECK(!in.empty(), "SIFT pyramid: empty descriptor image");
  const int threads = internal::ResolveThreads(num_threads);
  // 5-tap Gaussian, σ = 0.67, normalised.
  float k[5];
  float sum = 0;
  for (int i = -2; i <= 2; ++i) sum += (k[i + 2] = std::exp(-(i * i) / (2.0f * 0.67f * 0.67f)));
  for (float& v : k) v /= sum;
  SiftImage out;
  out.width = (in.width + 1) / 2;
  out.height = (in.height + 1) / 2;
  out.data.resize(static_cast<size_t>(out.width) * out.height * SiftImage::kDims);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    std::vector<float> col(static_cast<size_t>(in.width) * SiftImage::kDims);
#pragma omp for schedule(static)
    for (int y = 0; y < out.height; ++y) DownsampleRow(in, k, y, col.data(), &out);
  }
  return out;
}

namespace {

// One pyramid step of the release (PyramidModel::kRelease): the 5×5 Gaussian (σ = 0.67,
// replicated borders) on the byte descriptors, rounded to bytes, then imresize(·, 0.5,
// 'bicubic') (bicubic.h): ceil(w/2) × ceil(h/2), sample o centred at input 2o + 0.5. In float;
// internal::DownsampleSiftReleaseExact is the release's arithmetic. The input's rows come from
// make_rows(), one per thread: its Row(r) gives row r, valid while fewer than five other rows
// have been asked since.
template <typename MakeRows>
SiftImage DownsampleRelease(int w, int h, int num_threads, const MakeRows& make_rows) {
  const int threads = internal::ResolveThreads(num_threads);
  constexpr int kD = SiftImage::kDims;
  double gd[5];
  ReleaseGaussian(gd);
  float g[5];
  for (int t = 0; t < 5; ++t) g[t] = static_cast<float>(gd[t]);
  SiftImage out;
  out.width = (w + 1) / 2;
  out.height = (h + 1) / 2;
  out.data.resize(static_cast<size_t>(out.width) * out.height * kD);
  // imresize's passes (y first: equal scales) row by row on the Gaussian's rows as they are
  // needed. At scale ½ its weights are dyadic, so the float sums are exact: the same bytes as
  // BicubicResize in double.
  const FloatResizeTaps ty = BicubicFloatTaps(h, out.height, 0.5);
  const FloatResizeTaps tx = BicubicFloatTaps(w, out.width, 0.5);
  const size_t row = static_cast<size_t>(w) * kD;
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    auto rows = make_rows();
    std::vector<uint8_t> mid(row);
    RowCache<uint8_t> smooth(ty.stride + 1, row);  // an output row's taps span < stride rows
    const auto smooth_row = [&](int r, uint8_t* dst) {
      const uint8_t* src[5];
      for (int t = 0; t < 5; ++t) src[t] = rows.Row(std::clamp(r + t - 2, 0, h - 1));
      SmoothRowReleaseFast(src, w, g, dst);
    };
#pragma omp for schedule(static)
    for (int y = 0; y < out.height; ++y) {
      const uint8_t* taps[kMaxResizeTaps];
      const size_t first = static_cast<size_t>(y) * ty.stride;
      for (int t = 0; t < ty.count[y]; ++t) taps[t] = smooth.Get(ty.index[first + t], smooth_row);
      WeightedBytes(taps, &ty.weight[first], ty.count[y], row, mid.data());
      ResizeRowBytes(mid.data(), kD, tx, out.width, out.at(0, y));
    }
  }
  return out;
}

// Rows of a whole descriptor image.
struct WholeRows {
  const SiftImage* in;
  const uint8_t* Row(int r) const { return in->at(0, r); }
};

// Rows made on demand, into a cache of eight: a smoothed row reads five consecutive ones, and
// the smoothed rows are asked in increasing order.
struct MadeRows {
  explicit MadeRows(const ReleaseSiftRows& rows)
      : cursor(rows), cache(8, static_cast<size_t>(rows.width()) * SiftImage::kDims) {}
  const uint8_t* Row(int r) {
    return cache.Get(r, [&](int y, uint8_t* out) { cursor.Describe(y, out); });
  }
  ReleaseSiftRows::Cursor cursor;
  RowCache<uint8_t> cache;
};

}  // namespace

SiftImage DownsampleSiftRelease(const SiftImage& in, int num_threads) {
  RIVAGE_CHECK(!in.empty(), "SIFT pyramid: empty descriptor image");
  return DownsampleRelease(in.width, in.height, num_threads, [&] { return WholeRows{&in}; });
}

SiftImage DownsampleSiftRelease(const ReleaseSiftRows& rows, int num_threads) {
  return DownsampleRelease(rows.width(), rows.height(), num_threads,
                           [&] { return MadeRows(rows); });
}

namespace internal {

SiftImage DownsampleSiftReleaseExact(const SiftImage& in, int num_threads) {
  RIVAGE_CHECK(!in.empty(), "SIFT pyramid: empty descriptor image");
  const int threads = ResolveThreads(num_threads);
  constexpr int kD = SiftImage::kDims;
  double g[5];
  ReleaseGaussian(g);
  const int w = in.width, h = in.height;
  std::vector<uint8_t> smooth(in.data.size());
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    std::vector<double> col(static_cast<size_t>(w) * kD);
#pragma omp for schedule(static)
    for (int y = 0; y < h; ++y) {
      SmoothRowRelease(in, g, y, col.data(), smooth.data() + static_cast<size_t>(y) * w * kD);
    }
  }
  SiftImage out;
  out.width = (w + 1) / 2;
  out.height = (h + 1) / 2;
  out.data.resize(static_cast<size_t>(out.width) * out.height * kD);
  BicubicResizeExact(smooth.data(), w, h, kD, out.width, out.height, 0.5, 0.5, out.data.data(),
                     threads);
  return out;
}

}  // namespace internal

}  // namespace rivage::flow
