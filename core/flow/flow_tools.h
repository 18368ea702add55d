#pragma once

#include <opencv2/core/mat.hpp>

namespace rivage::flow {

// Image 2 warped onto image 1 by `flow` (CV_32FC2): out(p) = image2(p + flow(p)), bilinear,
// black outside.
cv::Mat WarpByFlow(const cv::Mat& image2, const cv::Mat& flow);

// Forward–backward consistency: p is consistent when ‖fwd(p) + bwd(p + fwd(p))‖ ≤ threshold
// (bwd read at the nearest pixel). Returns CV_8U: 255 consistent, 0 not, 0 also where p + fwd
// leaves the image. *fraction (optional) = consistent / pixels whose match is inside.
cv::Mat ConsistencyMap(const cv::Mat& forward, const cv::Mat& backward, float threshold,
                       double* fraction);

// An 8-bit view of a cost image (CV_32F): cost * 255 / full_scale, saturated; negative
// (undefined) costs become 255.
cv::Mat CostToImage(const cv::Mat& cost, float full_scale);

// Resizes to exactly width × height with area interpolation (aspect not kept).
cv::Mat ResizeArea(const cv::Mat& image, int width, int height);

}  // namespace rivage::flow
