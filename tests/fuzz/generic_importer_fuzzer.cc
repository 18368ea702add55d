// libFuzzer: the generic survey importer (camera.txt, then survey.csv after a "#---" line).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/survey/generic_importer.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const auto parts = fuzz::SplitParts(data, size, 2);
  fuzz::WriteInput("generic/camera.txt", parts[0]);
  fuzz::WriteInput("generic/survey.csv", parts[1]);
  ImportReport report;
  try {
    const Survey survey =
        ImportGenericSurvey(fuzz::WorkDir() + "/generic", GenericImportOptions(), &report);
    for (const Frame& f : survey.frames)
      if (!std::isfinite(f.x) || !std::isfinite(f.y)) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
