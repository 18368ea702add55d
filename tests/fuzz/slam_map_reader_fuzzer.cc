// libFuzzer: the workstation's SLAM result reader (slam/poses.csv, then landmarks.csv after a
// "#---" line).
#include <cstddef>
#include <cstdint>

#include "core/slam/slam_result_reader.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const auto parts = fuzz::SplitParts(data, size, 2);
  fuzz::WriteInput("slam/poses.csv", parts[0]);
  fuzz::WriteInput("slam/landmarks.csv", parts[1]);
  try {
    const slam::SlamMap map = slam::ReadSlamMap(fuzz::WorkDir() + "/slam");
    map.MeanReprojectionBefore();
    map.MeanReprojectionAfter();
  } catch (const Error&) {
  }
  return 0;
}
