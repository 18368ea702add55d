// librivage_align_cnn.so: the cnn method's network through OpenCV DNN (see cnn_network.h).
// Only OpenCV here: the plugin links nothing of Rivage's static libraries.
#include <opencv2/dnn.hpp>
#include <stdexcept>

#include "core/align/cnn_network.h"

namespace rivage::align {
namespace {

class DnnNetwork : public CnnNetwork {
 public:
  DnnNetwork(cv::dnn::Net net, CnnNetworkSpec spec)
      : net_(std::move(net)), spec_(std::move(spec)) {}
  cv::Mat Describe(const cv::Mat& bgr) override {
    // CaffeNet's input: BGR, 0-255, the ImageNet mean subtracted.
    const cv::Mat blob = cv::dnn::blobFromImage(bgr, 1.0, cv::Size(spec_.width, spec_.height),
                                                cv::Scalar(104, 117, 123), false, false);
    cv::Mat out;
    try {
      net_.setInput(blob);
      out = spec_.layer.empty() ? net_.forward() : net_.forward(spec_.layer);
    } catch (const cv::Exception& e) {
      throw std::runtime_error(spec_.model + ": the network failed: " + e.err);
    }
    cv::Mat flat = out.reshape(1, 1).clone();
    flat.convertTo(flat, CV_32F);
    const double n = cv::norm(flat);
    if (n > 0) flat /= n;
    return flat;
  }

 private:
  cv::dnn::Net net_;
  CnnNetworkSpec spec_;
};

}  // namespace
}  // namespace rivage::align

extern "C" rivage::align::CnnNetwork* RivageOpenCnnNetwork(
    const rivage::align::CnnNetworkSpec* spec, std::string* error) {
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNet(spec->model, spec->weights);
  } catch (const cv::Exception& e) {
    *error = spec->model + ": not a network OpenCV DNN can read (ONNX, Caffe, ...): " + e.err;
    return nullptr;
  }
  if (net.empty()) {
    *error = spec->model + ": not a network OpenCV DNN can read (empty)";
    return nullptr;
  }
  if (!spec->layer.empty() && net.getLayerId(spec->layer) < 0) {
    std::string names;
    for (const std::string& n : net.getLayerNames()) names += (names.empty() ? "" : ", ") + n;
    *error = spec->model + ": no layer '" + spec->layer + "' (layers: " + names + ")";
    return nullptr;
  }
  return new rivage::align::DnnNetwork(std::move(net), *spec);
}
