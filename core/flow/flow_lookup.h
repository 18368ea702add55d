#pragma once

#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace rivage::flow {

// Point correspondence through a dense flow (CV_32FC2, (u, v) from image 1 to image 2), for
// the workstation's linked crosshair. Points are in the flow's pixel grid (pixel centres at
// integer coordinates).

// The match in image 2 of point p of image 1: p + flow(p), the flow read bilinearly. Empty
// when p lies outside the flow.
std::optional<cv::Point2f> FlowForward(const cv::Mat& flow, cv::Point2f p);

// The point of image 1 whose match lies nearest to q of image 2 (flows need not be
// invertible: several pixels may land on q, or none). Empty when no match lies within
// `max_distance` pixels of q.
std::optional<cv::Point2f> FlowBackward(const cv::Mat& flow, cv::Point2f q,
                                        float max_distance = 3.0f);

}  // namespace rivage::flow
