// libFuzzer: the Symphony Lake importer (image_auxilliary.csv) must report, never crash.
#include <cstddef>
#include <cstdint>

#include "core/survey/symphony_importer.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  fuzz::WriteInput("140106/image_auxilliary.csv", {reinterpret_cast<const char*>(data), size});
  ImportReport report;
  try {
    const Survey survey =
        ImportSymphonySurvey(fuzz::WorkDir() + "/140106", SymphonyImportOptions(), &report);
    // What was kept must be usable: finite poses, a sane camera.
    for (const Frame& f : survey.frames)
      if (!std::isfinite(f.x) || !std::isfinite(f.t)) __builtin_trap();
    if (survey.camera.width <= 0 || survey.camera.height <= 0) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
