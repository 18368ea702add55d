// libFuzzer: the project file opener (core/project). Any bytes as P.rivage: opened read-only
// (as `project info` and the workstation do) and read through every listing, then opened as
// the writer (migrations run) and counted. A corrupt file must be an Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/project/project.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

// Reads everything `project info` and the workstation read. (No count invariants: SQLite's
// COUNT(*) may read a damaged index that disagrees with its table.)
void ReadAll(rivage::project::Project& project) {
  project.Surveys();
  for (const rivage::project::ComparisonRecord& c : project.Comparisons()) {
    project.Pairs(c.id);
    project.CountQuality(c.id);
  }
  project.Counts();
  project.CountQuality();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rivage;
  namespace fs = std::filesystem;
  const std::string dir = fuzz::WorkDir() + "/project";
  std::error_code ec;
  fs::remove_all(dir, ec);  // the previous input's WAL, shared memory and cache folder
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = fuzz::WriteInput("project/p.rivage", bytes);
  try {
    project::Project reader = project::Project::Open(path, project::OpenMode::kReadOnly);
    ReadAll(reader);
  } catch (const Error&) {
  }
  try {
    project::Project writer = project::Project::Open(path, project::OpenMode::kReadWrite);
    ReadAll(writer);
    writer.CheckIntegrity();
  } catch (const Error&) {
  }
  return 0;
}
