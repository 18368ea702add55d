#pragma once

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/flow/flow_eval.h"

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

// A view change about the image centre (cx, cy): rotation by `degrees`, scaling by `scale`,
// perspective (px, py per pixel, as in the homography's last row) and a shift.
inline cv::Matx33d ViewChange(double cx, double cy, double degrees, double scale, double px,
                              double py, double tx = 0, double ty = 0) {
  const double a = degrees * CV_PI / 180.0, c = scale * std::cos(a), s = scale * std::sin(a);
  const cv::Matx33d to_centre(1, 0, -cx, 0, 1, -cy, 0, 0, 1);
  const cv::Matx33d similarity(c, -s, cx + tx, s, c, cy + ty, 0, 0, 1);
  const cv::Matx33d perspective(1, 0, 0, 0, 1, 0, px, py, 1);
  return similarity * perspective * to_centre;
}

// A hard pair with known truth: b is `a` seen through homography h (a's pixel p lies at h·p in
// b), under other light: b = gain · (a / 255)^gamma · 255 + offset.
struct WarpedPair {
  cv::Mat a, b;
  cv::Mat truth;  // CV_32FC2, NaN where the match leaves b
};
inline WarpedPair WarpPair(const cv::Mat& a, const cv::Matx33d& h, double gain, double gamma,
                           double offset) {
  WarpedPair pair;
  pair.a = a;
  cv::Mat warped;
  cv::warpPerspective(a, warped, cv::Mat(h), a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::Mat lut(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i) {
    lut.at<uint8_t>(i) =
        cv::saturate_cast<uint8_t>(gain * std::pow(i / 255.0, gamma) * 255 + offset);
  }
  cv::LUT(warped, lut, pair.b);
  pair.truth = flow::HomographyFlow(h, a.cols, a.rows);
  return pair;
}

}  // namespace rivage::testing
