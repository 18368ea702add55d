#include "core/flow/dense_sift.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "core/flow/bp_kernels.h"
#include "core/flow/parallel.h"
#include "core/util/error.h"

namespace rivage {
namespace {

constexpr int kBins = 8;
constexpr int kCells = 4;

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
__attribute__((target_clones("avx2", "default"))) void DownsampleRow(const SiftImage& in,
                                                                     const float* k, int y,
                                                                     float* col, SiftImage* out) {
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
