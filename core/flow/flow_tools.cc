#include "core/flow/flow_tools.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace rivage::flow {

cv::Mat WarpByFlow(const cv::Mat& image2, const cv::Mat& flow) {
  RIVAGE_CHECK(flow.type() == CV_32FC2, "warp: flow must be CV_32FC2");
  cv::Mat map(flow.size(), CV_32FC2);
  for (int y = 0; y < flow.rows; ++y) {
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(y);
    cv::Vec2f* m = map.ptr<cv::Vec2f>(y);
    for (int x = 0; x < flow.cols; ++x) m[x] = cv::Vec2f(x + f[x][0], y + f[x][1]);
  }
  cv::Mat out;
  cv::remap(image2, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar::all(0));
  return out;
}

cv::Mat ConsistencyMap(const cv::Mat& fwd, const cv::Mat& bwd, float threshold, double* fraction) {
  RIVAGE_CHECK(fwd.type() == CV_32FC2 && bwd.type() == CV_32FC2,
               "consistency: flows must be CV_32FC2");
  cv::Mat out = cv::Mat::zeros(fwd.size(), CV_8U);
  int64_t inside = 0, good = 0;
  const double t2 = static_cast<double>(threshold) * threshold;
  for (int y = 0; y < fwd.rows; ++y) {
    const cv::Vec2f* f = fwd.ptr<cv::Vec2f>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < fwd.cols; ++x) {
      const int qx = static_cast<int>(std::lround(x + f[x][0]));
      const int qy = static_cast<int>(std::lround(y + f[x][1]));
      if (qx < 0 || qy < 0 || qx >= bwd.cols || qy >= bwd.rows) continue;
      ++inside;
      const cv::Vec2f b = bwd.at<cv::Vec2f>(qy, qx);
      // Squared lengths in double (exact for the integer flows SIFT Flow makes): hypot per
      // pixel cost more than the rest of the check.
      const double du = static_cast<double>(f[x][0]) + b[0],
                   dv = static_cast<double>(f[x][1]) + b[1];
      if (du * du + dv * dv <= t2) {
        o[x] = 255;
        ++good;
      }
    }
  }
  if (fraction != nullptr) *fraction = inside > 0 ? static_cast<double>(good) / inside : 0.0;
  return out;
}

cv::Mat CostToImage(const cv::Mat& cost, float full_scale) {
  RIVAGE_CHECK(cost.type() == CV_32F, "cost image must be CV_32F");
  cv::Mat out(cost.size(), CV_8U);
  for (int y = 0; y < cost.rows; ++y) {
    const float* c = cost.ptr<float>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < cost.cols; ++x) {
      o[x] = c[x] < 0 ? 255
                      : static_cast<uint8_t>(std::min(255.0f, c[x] * 255.0f / full_scale + 0.5f));
    }
  }
  return out;
}

cv::Mat ResizeArea(const cv::Mat& image, int width, int height) {
  RIVAGE_CHECK(width > 0 && height > 0, "resize: size must be positive");
  if (image.cols == width && image.rows == height) return image;
  cv::Mat out;
  cv::resize(image, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace rivage::flow
