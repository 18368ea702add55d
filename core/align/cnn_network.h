#pragma once

#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

namespace rivage::align {

// A user-supplied network run by OpenCV DNN, for the cnn method. It lives in a plugin,
// librivage_align_cnn.so, loaded on first use: OpenCV DNN and protobuf then load only for
// `--method cnn`, not at every start of rivage-cli (~12 ms of CPU each).
class CnnNetwork {
 public:
  virtual ~CnnNetwork() = default;
  // The whole-image descriptor of an 8-bit BGR image: the chosen layer's output, flattened to
  // one CV_32F row and L2-normalised. Not thread-safe (one network per thread). Throws
  // std::runtime_error with a message naming the model.
  virtual cv::Mat Describe(const cv::Mat& bgr) = 0;
};

struct CnnNetworkSpec {
  std::string model;    // ONNX, Caffe .prototxt, ... (anything cv::dnn::readNet reads)
  std::string weights;  // e.g. the .caffemodel beside a .prototxt; may be empty
  std::string layer;    // empty: the network's output
  int width = 227;
  int height = 227;
};

// Loads the plugin (beside the running program, or in ../bin or ../lib from it) and opens the
// network. Throws rivage::Error naming the model when it is not a network OpenCV DNN reads,
// or naming the plugin when it cannot be loaded.
std::unique_ptr<CnnNetwork> OpenCnnNetwork(const CnnNetworkSpec& spec);

}  // namespace rivage::align

// The plugin's one entry point: nullptr with *error set on failure.
extern "C" rivage::align::CnnNetwork* RivageOpenCnnNetwork(
    const rivage::align::CnnNetworkSpec* spec, std::string* error);
