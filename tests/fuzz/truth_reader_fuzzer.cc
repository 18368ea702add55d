// libFuzzer: the simulated surveys' truth readers (truth/poses.csv, scene.txt, changes.csv,
// points.csv, one after another separated by "#---" lines), on the text in memory as
// LoadSurveyTruth and LoadTruthPoints give it to their parsers. An empty part stands for an
// absent scene.txt or changes.csv.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/sim/truth_io.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const auto parts = fuzz::SplitParts(data, size, 4);
  auto optional = [](std::string_view part) -> std::optional<std::string_view> {
    if (part.empty()) return std::nullopt;
    return part;
  };
  try {
    ParseSurveyTruth("truth", parts[0], optional(parts[1]), optional(parts[2]));
  } catch (const Error&) {
  }
  try {
    ParseTruthPoints(parts[3], "truth/points.csv");
  } catch (const Error&) {
  }
  return 0;
}
