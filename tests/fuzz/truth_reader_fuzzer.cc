// libFuzzer: the simulated surveys' truth readers (truth/poses.csv, scene.txt, changes.csv,
// points.csv, one after another separated by "#---" lines).
#include <cstddef>
#include <cstdint>

#include "core/sim/truth_io.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  const auto parts = fuzz::SplitParts(data, size, 4);
  fuzz::WriteInput("survey/truth/poses.csv", parts[0]);
  fuzz::WriteInput("survey/truth/scene.txt", parts[1]);
  fuzz::WriteInput("survey/truth/changes.csv", parts[2]);
  fuzz::WriteInput("survey/truth/points.csv", parts[3]);
  const std::string dir = fuzz::WorkDir() + "/survey";
  try {
    LoadSurveyTruth(dir);
  } catch (const Error&) {
  }
  try {
    LoadTruthPoints(dir);
  } catch (const Error&) {
  }
  return 0;
}
