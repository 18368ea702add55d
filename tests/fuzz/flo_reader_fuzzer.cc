// libFuzzer: the Middlebury .flo reader.
#include <cstddef>
#include <cstdint>

#include "core/flow/flo_io.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const std::string path =
      fuzz::WriteInput("input.flo", {reinterpret_cast<const char*>(data), size});
  try {
    const cv::Mat flow = rivage::flow::ReadFlo(path);
    // A flow is only returned whole: its size matches the bytes read.
    if (12 + 8 * flow.total() > size) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
