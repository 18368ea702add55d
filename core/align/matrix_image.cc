#include "core/align/matrix_image.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace rivage::align {

cv::Mat RenderCostMatrix(const CostMatrix& matrix, const std::vector<PathCell>& path,
                         int max_side) {
  const int rows = static_cast<int>(matrix.rows()), cols = static_cast<int>(matrix.cols());
  if (rows == 0 || cols == 0) return cv::Mat(1, 1, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<float> finite;
  for (float v : matrix.values)
    if (std::isfinite(v)) finite.push_back(v);
  float lo = 0, hi = 1;
  if (!finite.empty()) {
    std::sort(finite.begin(), finite.end());
    lo = finite[static_cast<size_t>(0.02 * (finite.size() - 1))];
    hi = finite[static_cast<size_t>(0.98 * (finite.size() - 1))];
    if (!(hi > lo)) hi = lo + 1;
  }
  // JET maps 0 to dark blue and 255 to dark red: low cost (same place) takes 255.
  cv::Mat level(rows, cols, CV_8U);
  cv::Mat window(rows, cols, CV_8U);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const float v = matrix.at(i, j);
      window.at<uint8_t>(i, j) = std::isfinite(v);
      const float u = std::isfinite(v) ? std::clamp((hi - v) / (hi - lo), 0.0f, 1.0f) : 0.0f;
      level.at<uint8_t>(i, j) = static_cast<uint8_t>(std::lround(u * 255));
    }
  }
  cv::Mat colour;
  cv::applyColorMap(level, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(255, 255, 255), window == 0);
  for (const PathCell& c : path) colour.at<cv::Vec3b>(c.i, c.j) = cv::Vec3b(0, 0, 0);
  const int scale = std::max(1, max_side / std::max(rows, cols));
  cv::Mat out;
  cv::resize(colour, out, cv::Size(cols * scale, rows * scale), 0, 0, cv::INTER_NEAREST);
  return out;
}

}  // namespace rivage::align
