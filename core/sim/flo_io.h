#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

namespace rivage::sim {

// Middlebury .flo files: "PIEH" (float 202021.25), int32 width, int32 height, then
// width * height * 2 little-endian float32 (u, v) row by row. NaN marks unknown flow.
void WriteFlo(const std::string& path, const cv::Mat& flow);  // CV_32FC2
// Throws rivage::Error naming the file when it is not a valid .flo.
cv::Mat ReadFlo(const std::string& path);

}  // namespace rivage::sim
