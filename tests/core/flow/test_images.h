#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace rivage::testing {

// A smooth random texture (blurred noise, stretched to full contrast): rich gradients
// everywhere, so SIFT Flow has something to match at every pixel.
inline cv::Mat Texture(int width, int height, uint64_t seed, double blur = 1.5) {
  cv::RNG rng(seed);
  cv::Mat noise(height, width, CV_32F);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), blur);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  cv::Mat out;
  noise.convertTo(out, CV_8U);
  return out;
}

// The window of `big` at (x0, y0) of the given size, as its own image.
inline cv::Mat Crop(const cv::Mat& big, int x0, int y0, int width, int height) {
  return big(cv::Rect(x0, y0, width, height)).clone();
}

}  // namespace rivage::testing
