// libFuzzer: labels.csv and labels.json readers (core/labels), the halves of one input split at
// a "#---" line.
#include <cstddef>
#include <cstdint>

#include "core/labels/label_io.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const auto parts = rivage::fuzz::SplitParts(data, size, 2);
  try {
    labels::LabelsFromCsv(parts[0], "labels.csv");
  } catch (const Error&) {
  }
  try {
    labels::LabelsFromJson(parts[1], "labels.json");
  } catch (const Error&) {
  }
  return 0;
}
