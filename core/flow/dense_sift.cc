#include "core/flow/dense_sift.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "core/flow/parallel.h"
#include "core/util/error.h"

namespace rivage {
namespace {

constexpr int kBins = 8;
constexpr int kCells = 4;

// Four neighbouring pixels' values (GCC vector type) and the scalar helpers the descriptor
// normalisation is written with, for float and for lanes alike.
constexpr int kLanes = 4;
typedef float Lanes __attribute__((vector_size(kLanes * sizeof(float))));
typedef int LaneMask __attribute__((vector_size(kLanes * sizeof(int))));
inline float Min(float a, float b) { return std::min(a, b); }
inline float Max(float a, float b) { return std::max(a, b); }
inline float Sqrt(float a) { return std::sqrt(a); }
inline float Select(bool c, float a, float b) { return c ? a : b; }
// min/max with std::min/std::max's choice: (b < a) ? b : a and (a < b) ? b : a.
inline Lanes Min(Lanes a, Lanes b) { return b < a ? b : a; }
inline Lanes Max(Lanes a, Lanes b) { return a < b ? b : a; }
inline Lanes Sqrt(Lanes a) {
  Lanes r = a;
  for (int l = 0; l < kLanes; ++l) r[l] = std::sqrt(a[l]);
  return r;
}
inline Lanes Select(LaneMask c, Lanes a, Lanes b) { return c ? a : b; }

}  // namespace

void DenseSiftOptions::Check() const {
  RIVAGE_CHECK(cell_size >= 1 && cell_size <= 16, "dense SIFT: cell_size must be in [1, 16]");
  RIVAGE_CHECK(blur_sigma >= 0, "dense SIFT: blur_sigma must be >= 0");
  RIVAGE_CHECK(blur_sigma == 0 || (blur_size >= 1 && blur_size % 2 == 1),
               "dense SIFT: blur_size must be odd");
  RIVAGE_CHECK(norm_floor > 0, "dense SIFT: norm_floor must be > 0");
}

SiftImage ComputeDenseSift(const cv::Mat& image, const DenseSiftOptions& options, int num_threads) {
  options.Check();
  RIVAGE_CHECK(!image.empty(), "dense SIFT: empty image");
  RIVAGE_CHECK(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3),
               "dense SIFT: expects an 8-bit gray or BGR image");
  const int threads = flow_internal::ResolveThreads(num_threads);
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
  // Columns whose 4 cells all lie inside the image take the lane path below.
  const int x_lo = std::max(0, -offset[0]), x_hi = std::min(w, w - offset[kCells - 1]);

  SiftImage sift;
  sift.width = w;
  sift.height = h;
  sift.data.resize(static_cast<size_t>(w) * h * SiftImage::kDims);
  const float floor_norm = options.norm_floor;
  // Normalises one descriptor (element k from get(k)) into bytes, Lowe's scheme with the
  // contrast floor. Written once for a single pixel (float) and for kLanes neighbouring
  // pixels (one per lane); each lane does exactly the single-pixel operations, in the same
  // order, so both give the same bytes. The lanes overlap the long chains of the two sums.
  auto normalise = [&](auto zero, auto get, auto put) {
    using T = decltype(zero);
    T desc[SiftImage::kDims];
    T n2 = zero;
    for (int k = 0; k < SiftImage::kDims; ++k) {
      desc[k] = get(k);
      n2 += desc[k] * desc[k];
    }
    const T norm = Sqrt(n2);
    const T scale = 1.0f / Max(norm, zero + floor_norm);
    T c2 = zero;
    for (T& v : desc) {
      v = Min(v * scale, zero + 0.2f);
      c2 += v * v;
    }
    // Renormalise to the pre-clip norm: 1 for a normal patch, below 1 for a flat one, so
    // flat patches keep their low contrast.
    const T out_scale =
        Select(c2 > 0, 255.0f * Min(zero + 1.0f, norm / floor_norm) / Sqrt(c2), zero);
    for (int k = 0; k < SiftImage::kDims; ++k)
      put(k, Min(zero + 255.0f, desc[k] * out_scale + 0.5f));
  };
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int y = 0; y < h; ++y) {
    const float* rows[kCells][kBins];
    for (int j = 0; j < kCells; ++j) {
      const int cy = std::clamp(y + offset[j], 0, h - 1);
      for (int b = 0; b < kBins; ++b) rows[j][b] = planes[b].ptr<float>(cy);
    }
    // Element k = (j·4 + i)·8 + b: cell row j, cell column i, orientation b.
    auto scalar_pixel = [&](int x) {
      uint8_t* out = sift.at(x, y);
      normalise(
          0.0f,
          [&](int k) {
            const int j = k / (kCells * kBins), i = k / kBins % kCells, b = k % kBins;
            return rows[j][b][std::clamp(x + offset[i], 0, w - 1)];
          },
          [&](int k, float v) { out[k] = static_cast<uint8_t>(v); });
    };
    int x = 0;
    for (; x < std::min(x_lo, w); ++x) scalar_pixel(x);
    for (; x + kLanes <= x_hi; x += kLanes) {
      uint8_t bytes[SiftImage::kDims][kLanes];
      normalise(
          Lanes{},
          [&](int k) {
            const int j = k / (kCells * kBins), i = k / kBins % kCells, b = k % kBins;
            Lanes v;
            std::memcpy(&v, rows[j][b] + x + offset[i], sizeof v);
            return v;
          },
          [&](int k, Lanes v) {
            for (int l = 0; l < kLanes; ++l) bytes[k][l] = static_cast<uint8_t>(v[l]);
          });
      for (int l = 0; l < kLanes; ++l) {
        uint8_t* out = sift.at(x + l, y);
        for (int k = 0; k < SiftImage::kDims; ++k) out[k] = bytes[k][l];
      }
    }
    for (; x < w; ++x) scalar_pixel(x);
  }
  return sift;
}

namespace {

// One output row of DownsampleSift: the vertical pass on the rows around 2y into `col`, then
// the horizontal taps around 2x. Cloned for AVX2 (8 floats per vector instead of 4): the same
// multiplies and adds per element, no FMA, so the same bytes on every CPU.
__attribute__((target_clones("avx2", "default"))) void DownsampleRow(const SiftImage& in,
                                                                     const float* k, int y,
                                                                     float* col, SiftImage* out) {
  constexpr int kD = SiftImage::kDims;
  const size_t values = static_cast<size_t>(in.width) * kD;
  for (size_t i = 0; i < values; ++i) col[i] = 0.0f;
  for (int t = -2; t <= 2; ++t) {
    const int sy = std::clamp(2 * y + t, 0, in.height - 1);
    const uint8_t* src = in.at(0, sy);
    const float wt = k[t + 2];
    for (size_t i = 0; i < values; ++i) col[i] += wt * src[i];
  }
  for (int x = 0; x < out->width; ++x) {
    float acc[kD] = {};
    for (int t = -2; t <= 2; ++t) {
      const float* c = col + static_cast<size_t>(std::clamp(2 * x + t, 0, in.width - 1)) * kD;
      const float wt = k[t + 2];
      for (int d = 0; d < kD; ++d) acc[d] += wt * c[d];
    }
    uint8_t* o = out->at(x, y);
    for (int d = 0; d < kD; ++d) o[d] = static_cast<uint8_t>(std::min(255.0f, acc[d] + 0.5f));
  }
}

}  // namespace

SiftImage DownsampleSift(const SiftImage& in, int num_threads) {
  RIVAGE_CHECK(!in.empty(), "SIFT pyramid: empty descriptor image");
  const int threads = flow_internal::ResolveThreads(num_threads);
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

}  // namespace rivage
