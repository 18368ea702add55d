#pragma once

#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>

namespace rivage::flow {

// Endpoint-error statistics of a flow against ground truth (the figures of docs/benchmarks.md).
struct FlowErrorStats {
  long pixels = 0;  // pixels with known truth
  double median_epe = 0.0;
  double mean_epe = 0.0;
  double within_1px = 0.0;  // fractions of `pixels`
  double within_3px = 0.0;
};

// Stereo truth (Middlebury): 8-bit disparity at its own resolution, 0 = unknown; the flow is
// left → right, so the true flow is (−d, 0) scaled to the flow's size. Sampled as
// shared/checks/flow_eval.py does.
FlowErrorStats EvaluateAgainstDisparity(const cv::Mat& flow, const cv::Mat& disparity);
// Dense truth (CV_32FC2, same size); non-finite or |value| > 1e9 = unknown. valid (optional,
// CV_8U) restricts the scored pixels, e.g. to the shore.
FlowErrorStats EvaluateAgainstFlow(const cv::Mat& flow, const cv::Mat& truth,
                                   const cv::Mat& valid = cv::Mat());

// The true flow of a planar scene: h maps image-1 pixels to image-2 pixels at a resolution
// `scale_x`, `scale_y` times the flow's (pixel centres aligned, as shared/checks/flow_eval.py
// --homography scores graffiti's H1to3p.xml); CV_32FC2 of width × height, NaN (unknown) where
// the match leaves image 2, which has the flow's size.
cv::Mat HomographyFlow(const cv::Matx33d& h, int width, int height, double scale_x = 1.0,
                       double scale_y = 1.0);

}  // namespace rivage::flow
