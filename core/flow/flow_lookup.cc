#include "core/flow/flow_lookup.h"

#include <cmath>

#include "core/util/error.h"

namespace rivage::flow {

std::optional<cv::Point2f> FlowForward(const cv::Mat& flow, cv::Point2f p) {
  RIVAGE_CHECK(flow.empty() || flow.type() == CV_32FC2, "FlowForward: the flow must be CV_32FC2");
  if (flow.empty() || !(p.x >= 0.f && p.y >= 0.f) || p.x > flow.cols - 1 || p.y > flow.rows - 1)
    return std::nullopt;
  const int x0 = std::min(static_cast<int>(p.x), flow.cols - 1);
  const int y0 = std::min(static_cast<int>(p.y), flow.rows - 1);
  const int x1 = std::min(x0 + 1, flow.cols - 1), y1 = std::min(y0 + 1, flow.rows - 1);
  const float ax = p.x - x0, ay = p.y - y0;
  const cv::Vec2f f00 = flow.at<cv::Vec2f>(y0, x0), f01 = flow.at<cv::Vec2f>(y0, x1);
  const cv::Vec2f f10 = flow.at<cv::Vec2f>(y1, x0), f11 = flow.at<cv::Vec2f>(y1, x1);
  const cv::Vec2f f = (1 - ay) * ((1 - ax) * f00 + ax * f01) + ay * ((1 - ax) * f10 + ax * f11);
  return cv::Point2f(p.x + f[0], p.y + f[1]);
}

std::optional<cv::Point2f> FlowBackward(const cv::Mat& flow, cv::Point2f q, float max_distance) {
  RIVAGE_CHECK(flow.empty() || flow.type() == CV_32FC2, "FlowBackward: the flow must be CV_32FC2");
  // A linear scan: 0.3 M pixels at 704x480 take about a millisecond, well within a mouse move.
  float best = max_distance * max_distance;
  std::optional<cv::Point2f> found;
  for (int y = 0; y < flow.rows; ++y) {
    const cv::Vec2f* row = flow.ptr<cv::Vec2f>(y);
    for (int x = 0; x < flow.cols; ++x) {
      const float dx = x + row[x][0] - q.x, dy = y + row[x][1] - q.y;
      const float d = dx * dx + dy * dy;
      if (d <= best) {
        best = d;
        found = cv::Point2f(static_cast<float>(x), static_cast<float>(y));
      }
    }
  }
  return found;
}

}  // namespace rivage::flow
