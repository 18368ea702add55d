// libFuzzer: the JPEG and PNG decoders' wrappers (core/util/image_io), in both modes.
#include <cstddef>
#include <cstdint>

#include <opencv2/core.hpp>

#include "core/util/error.h"
#include "core/util/image_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const std::string path = fuzz::WriteInput("image", {reinterpret_cast<const char*>(data), size});
  for (const ImageMode mode : {ImageMode::kGray, ImageMode::kColor}) {
    try {
      const cv::Mat image = ReadImage(path, mode);
      if (image.empty() || image.depth() != CV_8U) __builtin_trap();
    } catch (const Error&) {
    }
  }
  return 0;
}
