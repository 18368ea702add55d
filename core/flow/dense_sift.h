#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/flow/huge_page_allocator.h"
#include "core/flow/row_cache.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rivage::flow {

// Which dense SIFT (DenseSiftOptions::descriptor).
enum class SiftDescriptor {
  // The original release's (Liu et al.'s mexDenseSIFT): colour gradients (the channel of
  // largest magnitude), cos⁹ orientation bands, its cell filter, v / (‖v‖ + 0.01); in float,
  // within one byte of the release's bytes (internal::ReleaseDenseSiftExact has them exactly).
  // The default since 2026-12-23: nearly contrast-free, it holds under the light changes where
  // kLowe falls below the original release (docs/benchmarks.md).
  kRelease,
  // Rivage's first descriptor (the default until 2026-12-23): gray, central differences, linear
  // orientation binning, triangular cells, Lowe's clipping at 0.2 with a contrast floor
  // (norm_floor).
  kLowe,
};

// Dense SIFT as in the SIFT Flow demo: one 128-D descriptor (4×4 cells × 8 orientations)
// at every pixel, grid spacing 1.
struct DenseSiftOptions {
  SiftDescriptor descriptor = SiftDescriptor::kRelease;
  int cell_size = 3;  // pixels per cell side (the demo's value); a descriptor spans 4 cells
  // Pre-blur before gradients (the demo: 7×7 Gaussian, σ = 1; kRelease blurs the 8-bit image
  // per channel and rounds, as the demo's imfilter). It changes the energy scale a lot, so the
  // energy defaults assume it. 0 disables.
  double blur_sigma = 1.0;
  int blur_size = 7;
  // kLowe only: descriptors are L2-normalised, clipped at 0.2 and renormalised (Lowe's scheme),
  // then scaled by 255 into bytes. Patches whose gradient norm is below this floor (flat
  // water, sky) are divided by the floor instead, so noise is not blown up to full contrast.
  float norm_floor = 0.05f;
  void Check() const;
};

// A dense descriptor image: 128 contiguous bytes per pixel, row-major (SIMD-friendly: one
// descriptor is eight 16-byte vectors).
struct SiftImage {
  static constexpr int kDims = 128;
  int width = 0;
  int height = 0;
  std::vector<uint8_t, HugePageAllocator<uint8_t>> data;

  bool empty() const { return data.empty(); }
  const uint8_t* at(int x, int y) const {
    return data.data() + (static_cast<size_t>(y) * width + x) * kDims;
  }
  uint8_t* at(int x, int y) { return data.data() + (static_cast<size_t>(y) * width + x) * kDims; }
};

// image: 8-bit gray or BGR (kLowe converts it to gray). num_threads 0 = all cores.
SiftImage ComputeDenseSift(const cv::Mat& image, const DenseSiftOptions& options,
                           int num_threads = 0);

// The release's descriptor (SiftDescriptor::kRelease) row by row, for a descriptor image that
// is never whole in memory (the finest level of ComputeSiftFlow's pyramids): the image's
// blurred copy, shared by the threads, each with a Cursor of its own.
class ReleaseSiftRows {
 public:
  ReleaseSiftRows(const cv::Mat& image, const DenseSiftOptions& options);
  int width() const { return blurred_.cols; }
  int height() const { return blurred_.rows; }
  // Every row: ComputeDenseSift's image.
  SiftImage DescribeAll(int num_threads = 0) const;

  // One thread's rows: in increasing order each costs one row's arithmetic (the rows of bands
  // it shares with its neighbours are kept in small caches); in any order, the same bytes.
  class Cursor {
   public:
    explicit Cursor(const ReleaseSiftRows& rows);
    void Describe(int y, uint8_t* out);  // width() × 128 bytes

   private:
    const ReleaseSiftRows& rows_;
    std::vector<uint8_t> padded_;
    std::vector<float> band_;
    internal::RowCache<float> pooled_x_;
    internal::RowCache<float> pooled_;
  };

 private:
  cv::Mat blurred_;
  int cell_size_ = 0;
  // Read as one 8-float vector each: clang loads them aligned, whatever the loading type says.
  alignas(32) float cosk_[8] = {};
  alignas(32) float sink_[8] = {};
};

// One pyramid step on descriptors (as the original builds its pyramid on SIFT images):
// a 5×5 Gaussian (σ = 0.67) then ×0.5 decimation (coarse pixel x at fine 2x); size becomes
// ceil(w/2) × ceil(h/2).
SiftImage DownsampleSift(const SiftImage& sift, int num_threads = 0);
// The release's step: the same Gaussian rounded to bytes, then MATLAB's imresize(·, 0.5,
// 'bicubic') (bicubic.h): coarse pixel x centred at fine 2x + 0.5.
SiftImage DownsampleSiftRelease(const SiftImage& sift, int num_threads = 0);
// The same step on the descriptor image `rows` makes, which is never whole (the same bytes).
SiftImage DownsampleSiftRelease(const ReleaseSiftRows& rows, int num_threads = 0);

namespace internal {
// kRelease's descriptor and DownsampleSiftRelease as the release computes them (double,
// scalar, its order of operations): byte for byte the release's output
// (release_model_test.cc). The versions above compute in float, vectorised, and stay within
// one byte of these; dense_sift_test.cc measures how many bytes differ.
SiftImage ReleaseDenseSiftExact(const cv::Mat& image, const DenseSiftOptions& options,
                                int num_threads = 0);
SiftImage DownsampleSiftReleaseExact(const SiftImage& sift, int num_threads = 0);
}  // namespace internal

// L1 distance between two descriptors: eight SSE2 SADs (x86-64 baseline), inline because the
// data term calls it n² times per pixel.
inline int SiftDistance(const uint8_t* a, const uint8_t* b) {
#if defined(__SSE2__)
  __m128i acc = _mm_setzero_si128();
  for (int i = 0; i < SiftImage::kDims; i += 16) {
    const __m128i va = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + i));
    const __m128i vb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + i));
    acc = _mm_add_epi64(acc, _mm_sad_epu8(va, vb));
  }
  return _mm_cvtsi128_si32(acc) + _mm_extract_epi16(acc, 4);
#else
  int s = 0;
  for (int i = 0; i < SiftImage::kDims; ++i) s += a[i] > b[i] ? a[i] - b[i] : b[i] - a[i];
  return s;
#endif
}

}  // namespace rivage::flow
