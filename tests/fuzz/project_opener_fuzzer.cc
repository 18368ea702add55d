// libFuzzer: the project file opener (core/project). Any bytes as a project file: opened
// read-only (as `project info` and the workstation do) and read through every listing, then
// opened as the writer (migrations run) and checked. A corrupt file must be an Error, never a
// crash. The bytes go through Project::OpenBytes (the same header checks, validation and
// migrations as Open, on an in-memory copy): on a file, each input cost ~1 ms of file system
// calls (opens, locks, the WAL and its shared memory), ~900 executions/s at best.
// tests/core/project/project_test.cc checks that OpenBytes and Open agree on the corpus.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/project/project.h"
#include "core/util/error.h"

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
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    project::Project reader =
        project::Project::OpenBytes(bytes, "p.rivage", project::OpenMode::kReadOnly);
    ReadAll(reader);
  } catch (const Error&) {
  }
  try {
    project::Project writer =
        project::Project::OpenBytes(bytes, "p.rivage", project::OpenMode::kReadWrite);
    ReadAll(writer);
    writer.CheckIntegrity();
  } catch (const Error&) {
  }
  return 0;
}
