// librivage_opencv_flows.so: OpenCV's DIS, Farnebäck and DeepFlow for register --bench
// (opencv_flows.h). Ordinary linked calls into OpenCV: only OpenCV here, nothing of Rivage's
// static libraries.
#include <cstring>

#include <opencv2/optflow.hpp>
#include <opencv2/video/tracking.hpp>

#include "app/cli/opencv_flows.h"

extern "C" bool RivageOpenCvFlow(const char* method, const cv::Mat* grey_a, const cv::Mat* grey_b,
                                 cv::Mat* flow, std::string* error) {
  try {
    if (std::strcmp(method, "opencv-dis-medium") == 0) {
      // Made once, as a benchmark's repeated runs should not time the set-up.
      static const cv::Ptr<cv::DISOpticalFlow> dis =
          cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
      dis->calc(*grey_a, *grey_b, *flow);
    } else if (std::strcmp(method, "opencv-farneback") == 0) {
      cv::calcOpticalFlowFarneback(*grey_a, *grey_b, *flow, 0.5, 5, 15, 5, 7, 1.5, 0);
    } else if (std::strcmp(method, "opencv-deepflow") == 0) {
      static const cv::Ptr<cv::DenseOpticalFlow> deep = cv::optflow::createOptFlow_DeepFlow();
      deep->calc(*grey_a, *grey_b, *flow);
    } else {
      *error = std::string("unknown OpenCV flow '") + method + "'";
      return false;
    }
  } catch (const cv::Exception& e) {
    *error = std::string(method) + ": " + e.err;
    return false;
  }
  return true;
}
