#pragma once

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
// rounds half away from zero and saturates, as imresize does on uint8 images.
void BicubicResize(const unsigned char* in, int width, int height, int channels, int out_width,
                   int out_height, double scale_x, double scale_y, unsigned char* out,
                   int num_threads);
void BicubicResize(const double* in, int width, int height, int out_width, int out_height,
                   double scale_x, double scale_y, double* out);

}  // namespace rivage::flow
