#include "core/flow/flow_eval.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/util/error.h"

namespace rivage {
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

}  // namespace rivage
