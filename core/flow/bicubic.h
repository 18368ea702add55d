#pragma once

#include <cstddef>
#include <vector>

namespace rivage::flow {

// One dimension of MATLAB's imresize(..., 'bicubic') as documented: the Keys cubic (a = −0.5),
// stretched by 1/scale when shrinking (antialiasing), output sample o centred at
// (o + 0.5) / scale − 0.5 in the input, symmetric (mirrored) borders, weights normalised to
// sum 1. The original SIFT Flow release builds its pyramid and seeds each level's windows
// with it; Rivage uses it for the same model (sift_flow.h).
struct ResizeTaps {
  int taps = 0;                // per output sample
  std::vector<double> weight;  // [o * taps + t]
  std::vector<int> index;      // input sample of each weight
};
ResizeTaps BicubicTaps(int in_length, int out_length, double scale);

// Resizes a row-major planar image of `channels` interleaved values per pixel along x then y
// or y then x (the smaller scale first, as imresize; ties: y first). For bytes, each pass
// rounds half away from zero and saturates, as imresize does on uint8 images; it sums in float
// (scales down to 1/4), within one byte of internal::BicubicResizeExact. With equal scales the
// two passes run row by row (no intermediate image).
void BicubicResize(const unsigned char* in, int width, int height, int channels, int out_width,
                   int out_height, double scale_x, double scale_y, unsigned char* out,
                   int num_threads);
void BicubicResize(const double* in, int width, int height, int out_width, int out_height,
                   double scale_x, double scale_y, double* out);

// The byte resize's passes, for callers that fuse them with their own row work
// (DownsampleSiftRelease). Each output sample's non-zero taps, in float:
constexpr int kMaxResizeTaps = 18;  // a scale of 1/4
struct FloatResizeTaps {
  int stride = 0;          // slots per output sample
  std::vector<int> count;  // non-zero taps of output o, at [o * stride, o * stride + count)
  std::vector<float> weight;
  std::vector<int> index;  // input sample of each weight
};
FloatResizeTaps BicubicFloatTaps(int in_length, int out_length, double scale);
// dst[i] = Σ_t weight[t] · src[t][i] for i < count, summed in float in tap order, rounded half
// away from zero and saturated to a byte: one output row of a pass along y.
void WeightedBytes(const unsigned char* const* src, const float* weight, int taps, size_t count,
                   unsigned char* dst);
// One row along x: output pixel o (`channels` values) from the row's pixels at o's taps.
void ResizeRowBytes(const unsigned char* row, int channels, const FloatResizeTaps& taps,
                    int out_length, unsigned char* out);

namespace internal {
// The byte resize summed in double as imresize does (the release's pyramid byte for byte).
void BicubicResizeExact(const unsigned char* in, int width, int height, int channels, int out_width,
                        int out_height, double scale_x, double scale_y, unsigned char* out,
                        int num_threads);
}  // namespace internal

}  // namespace rivage::flow
