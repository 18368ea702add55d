// libFuzzer: the generic survey importer's parsers (camera.txt, then survey.csv after a "#---"
// line), on the text in memory as ImportGenericSurvey gives it to them (images not looked for).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/survey/generic_importer.h"
#include "core/util/error.h"
#include "core/util/text_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const auto parts = fuzz::SplitParts(data, size, 2);
  GenericImportOptions options;
  options.check_images = false;
  ImportReport report;
  Survey survey;
  survey.root = "/fuzz/generic";
  survey.id = "generic";
  try {
    ParseGenericCamera(StripUtf8Bom(parts[0]), "camera.txt", &survey.camera, &report);
    if (survey.camera.width <= 0 || survey.camera.height <= 0) __builtin_trap();
    ParseGenericCsv(StripUtf8Bom(parts[1]), "survey.csv", options, &survey, &report);
    for (const Frame& f : survey.frames)
      if (!std::isfinite(f.x) || !std::isfinite(f.y)) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
