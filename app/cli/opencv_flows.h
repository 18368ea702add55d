#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

// OpenCV's own dense flows, which `register --bench` times against SIFT Flow. They live in a
// plugin, librivage_opencv_flows.so beside the programs (linking opencv_video and
// opencv_optflow), opened with dlopen only for --bench: linked into rivage-cli, those
// modules and their dependencies (dnn, protobuf, GDAL, ...) would load at every start.

namespace rivage::cli {

// The flows the plugin computes, by the name --bench prints.
inline constexpr const char* kOpenCvFlows[] = {"opencv-dis-medium", "opencv-farneback",
                                               "opencv-deepflow"};

inline constexpr char kOpenCvFlowsPlugin[] = "librivage_opencv_flows.so";

// The type of the plugin's one entry point, RivageOpenCvFlow below.
using OpenCvFlowFn = bool (*)(const char* method, const cv::Mat* grey_a, const cv::Mat* grey_b,
                              cv::Mat* flow, std::string* error);

}  // namespace rivage::cli

// Computes the flow `method` (a name of kOpenCvFlows) from 8-bit grey A to B into *flow
// (CV_32FC2, A's pixels -> B); false with *error set for an unknown method or an OpenCV error.
extern "C" bool RivageOpenCvFlow(const char* method, const cv::Mat* grey_a, const cv::Mat* grey_b,
                                 cv::Mat* flow, std::string* error);
