// libFuzzer: the JPEG and PNG decoders' wrappers (core/util/image_io), in both modes, on the
// bytes in memory (DecodeImage: what ReadImage runs once it has read the file).
#include <cstddef>
#include <cstdint>

#include <opencv2/core.hpp>

#include "core/util/error.h"
#include "core/util/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  for (const ImageMode mode : {ImageMode::kGray, ImageMode::kColor}) {
    try {
      const cv::Mat image = DecodeImage(data, size, "image", mode);
      if (image.empty() || image.depth() != CV_8U) __builtin_trap();
    } catch (const Error&) {
    }
  }
  return 0;
}
