// libFuzzer: the Middlebury .flo reader, on the bytes in memory (the stream reader that
// ReadFlo(path) itself uses).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/flow/flo_io.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const cv::Mat flow = flow::ReadFlo(in, "input.flo");
    // A flow is only returned whole: its size matches the bytes read.
    if (12 + 8 * flow.total() > size) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
