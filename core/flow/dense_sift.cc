#include "core/flow/dense_sift.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "core/flow/bicubic.h"
#include "core/flow/bp_kernels.h"
#include "core/flow/parallel.h"
#include "core/util/error.h"
#include "core/util/simd.h"

namespace rivage::flow {
namespace {

constexpr int kBins = 8;
constexpr int kCells = 4;

// The release's descriptor (SiftDescriptor::kRelease): the gradient of the colour channel with
// the largest magnitude (5-tap derivative (1, −8, 0, 8, −1) / 12 on the image scaled to
// [0, 1]), 8 orientation bands max(0, cos(θ − θ_k))⁹ · magnitude, pooled by the release's
// cell filter (taps 0.25 at −cell and 1 at −cell+2 … +1 along each axis), sampled at offsets
// −cell, 0, cell, 2·cell, then v / (‖v‖₂ + 0.01) · 255 truncated to bytes. Computed in double,
// in the release's order of operations.
SiftImage ReleaseDenseSift(const cv::Mat& image, const DenseSiftOptions& options, int threads) {
  cv::Mat src = image;
  if (options.blur_sigma > 0) {
    // The demo's imfilter on uint8: in double, rounded half away from zero.
    const cv::Mat k = cv::getGaussianKernel(options.blur_size, options.blur_sigma, CV_64F);
    cv::Mat f;
    image.convertTo(f, CV_64F);
    cv::sepFilter2D(f, f, CV_64F, k, k, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    src.create(image.size(), image.type());
    const double* in = f.ptr<double>();
    uint8_t* out = src.ptr<uint8_t>();
    for (size_t i = 0; i < f.total() * f.channels(); ++i) {
      out[i] = static_cast<uint8_t>(std::min(255.0, std::floor(in[i] + 0.5)));
    }
  }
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
  const int threads = internal::ResolveThreads(num_threads);
  if (options.descriptor == SiftDescriptor::kRelease)
    return ReleaseDenseSift(image, options, threads);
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

// One row of DownsampleSiftRelease's Gaussian: the five rows around y into `col`, then the five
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

// One pyramid step of the release (PyramidModel::kRelease): the 5×5 Gaussian (σ = 0.67,
// replicated borders) on the byte descriptors, rounded to bytes, then imresize(·, 0.5,
// 'bicubic') (bicubic.h): ceil(w/2) × ceil(h/2), sample o centred at input 2o + 0.5.
SiftImage DownsampleSiftRelease(const SiftImage& in, int num_threads) {
  RIVAGE_CHECK(!in.empty(), "SIFT pyramid: empty descriptor image");
  const int threads = internal::ResolveThreads(num_threads);
  constexpr int kD = SiftImage::kDims;
  double g[5], sum = 0;
  for (int i = -2; i <= 2; ++i) sum += (g[i + 2] = std::exp(-(i * i) / (2 * 0.67 * 0.67)));
  for (double& v : g) v /= sum;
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
  BicubicResize(smooth.data(), w, h, kD, out.width, out.height, 0.5, 0.5, out.data.data(), threads);
  return out;
}

}  // namespace rivage::flow
