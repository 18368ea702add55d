// libFuzzer: the workstation's SLAM result reader (slam/poses.csv, then landmarks.csv after a
// "#---" line), on the text in memory as ReadSlamMap gives it to its parser.
#include <cstddef>
#include <cstdint>

#include "core/slam/slam_result_reader.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const auto parts = fuzz::SplitParts(data, size, 2);
  try {
    const slam::SlamMap map = slam::ParseSlamMap("slam", parts[0], parts[1]);
    map.MeanReprojectionBefore();
    map.MeanReprojectionAfter();
  } catch (const Error&) {
  }
  return 0;
}
