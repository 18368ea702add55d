#pragma once

#include <iosfwd>
#include <string>

#include <opencv2/core/mat.hpp>

namespace rivage::flow {

// Middlebury .flo files (readable by every optical-flow tool): the float 202021.25 ("PIEH"),
// int32 width, int32 height, then width*height (u, v) float pairs, row-major, little endian.
// Flows are CV_32FC2 images: (u, v) = displacement from a pixel of image 1 to its match.
void WriteFlo(const std::string& path, const cv::Mat& flow);
// Throws rivage::Error naming the file when it is missing, truncated or not a .flo.
cv::Mat ReadFlo(const std::string& path);
// The same from a stream (a file's, or bytes in memory); `name` stands for it in messages.
cv::Mat ReadFlo(std::istream& in, const std::string& name);

}  // namespace rivage::flow
