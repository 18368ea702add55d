// libFuzzer: the Symphony Lake importer's parser (image_auxilliary.csv) must report, never
// crash; on the text in memory as ImportSymphonySurvey gives it (images not looked for).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/survey/symphony_importer.h"
#include "core/util/error.h"
#include "core/util/text_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const std::string text(StripUtf8Bom({reinterpret_cast<const char*>(data), size}));
  SymphonyImportOptions options;
  options.check_images = false;
  ImportReport report;
  Survey survey;
  survey.root = "/fuzz/140106";
  survey.id = "140106";
  survey.origin = options.origin;
  try {
    ParseSymphonyCsv(text, "image_auxilliary.csv", options, &survey, &report);
    // What was kept must be usable: finite poses, a sane camera.
    for (const Frame& f : survey.frames)
      if (!std::isfinite(f.x) || !std::isfinite(f.t)) __builtin_trap();
    if (survey.camera.width <= 0 || survey.camera.height <= 0) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
