#include "core/flow/flow_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/util/error.h"

namespace rivage::flow {
namespace {

FlowErrorStats Summarise(std::vector<double>* errors) {
  FlowErrorStats s;
  s.pixels = static_cast<long>(errors->size());
  if (errors->empty()) return s;
  std::sort(errors->begin(), errors->end());
  s.median_epe = (*errors)[errors->size() / 2];
  double sum = 0;
  long one = 0, three = 0;
  for (double e : *errors) {
    sum += e;
    one += e <= 1.0;
    three += e <= 3.0;
  }
  s.mean_epe = sum / errors->size();
  s.within_1px = static_cast<double>(one) / errors->size();
  s.within_3px = static_cast<double>(three) / errors->size();
  return s;
}

}  // namespace

FlowErrorStats EvaluateAgainstDisparity(const cv::Mat& flow, const cv::Mat& disparity) {
  RIVAGE_CHECK(flow.type() == CV_32FC2, "flow evaluation: flow must be CV_32FC2");
  RIVAGE_CHECK(disparity.type() == CV_8U && !disparity.empty(),
               "flow evaluation: disparity must be 8-bit gray");
  const double sx = static_cast<double>(disparity.cols) / flow.cols;
  const double sy = static_cast<double>(disparity.rows) / flow.rows;
  std::vector<double> errors;
  for (int y = 0; y < flow.rows; ++y) {
    const uint8_t* row =
        disparity.ptr<uint8_t>(std::min(disparity.rows - 1, static_cast<int>((y + 0.5) * sy)));
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(y);
    for (int x = 0; x < flow.cols; ++x) {
      const int d = row[std::min(disparity.cols - 1, static_cast<int>((x + 0.5) * sx))];
      if (d == 0) continue;
      errors.push_back(std::isfinite(f[x][0]) && std::isfinite(f[x][1])
                           ? std::hypot(f[x][0] + d / sx, f[x][1])
                           : 1e9);
    }
  }
  return Summarise(&errors);
}

FlowErrorStats EvaluateAgainstFlow(const cv::Mat& flow, const cv::Mat& truth,
                                   const cv::Mat& valid) {
  RIVAGE_CHECK(flow.type() == CV_32FC2 && truth.type() == CV_32FC2 && flow.size() == truth.size(),
               "flow evaluation: flow and truth must be CV_32FC2 of the same size");
  RIVAGE_CHECK(valid.empty() || (valid.type() == CV_8U && valid.size() == flow.size()),
               "flow evaluation: the valid mask must be 8-bit, the flow's size");
  std::vector<double> errors;
  for (int y = 0; y < flow.rows; ++y) {
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(y);
    const cv::Vec2f* t = truth.ptr<cv::Vec2f>(y);
    for (int x = 0; x < flow.cols; ++x) {
      if (!valid.empty() && valid.at<uint8_t>(y, x) == 0) continue;
      if (!std::isfinite(t[x][0]) || !std::isfinite(t[x][1]) || std::abs(t[x][0]) > 1e9 ||
          std::abs(t[x][1]) > 1e9)
        continue;
      errors.push_back(std::isfinite(f[x][0]) && std::isfinite(f[x][1])
                           ? std::hypot(f[x][0] - t[x][0], f[x][1] - t[x][1])
                           : 1e9);
    }
  }
  return Summarise(&errors);
}

cv::Mat HomographyFlow(const cv::Matx33d& h, int width, int height, double scale_x,
                       double scale_y) {
  RIVAGE_CHECK(width > 0 && height > 0 && scale_x > 0 && scale_y > 0,
               "homography flow: size and scales must be > 0");
  const float unknown = std::numeric_limits<float>::quiet_NaN();
  const double ow = width * scale_x, oh = height * scale_y;
  cv::Mat flow(height, width, CV_32FC2);
  for (int y = 0; y < height; ++y) {
    cv::Vec2f* f = flow.ptr<cv::Vec2f>(y);
    for (int x = 0; x < width; ++x) {
      const double X = (x + 0.5) * scale_x - 0.5, Y = (y + 0.5) * scale_y - 0.5;
      const double z = h(2, 0) * X + h(2, 1) * Y + h(2, 2);
      const double X2 = (h(0, 0) * X + h(0, 1) * Y + h(0, 2)) / z;
      const double Y2 = (h(1, 0) * X + h(1, 1) * Y + h(1, 2)) / z;
      if (!(z > 0 && X2 >= 0 && X2 < ow && Y2 >= 0 && Y2 < oh)) {
        f[x] = cv::Vec2f(unknown, unknown);
        continue;
      }
      f[x] = cv::Vec2f(static_cast<float>((X2 + 0.5) / scale_x - 0.5 - x),
                       static_cast<float>((Y2 + 0.5) / scale_y - 0.5 - y));
    }
  }
  return flow;
}

}  // namespace rivage::flow
