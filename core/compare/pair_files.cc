#include "core/compare/pair_files.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "core/flow/flo_io.h"
#include "core/util/atomic_output.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/image_io.h"
#include "core/util/text.h"

namespace rivage::compare {

void WritePairFiles(const std::string& dir, const RegisteredPair& pair) {
  namespace fs = std::filesystem;
  const fs::path target(dir);
  const fs::path tmp = target.string() + ".tmp" + std::to_string(getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  CreateDirectories(tmp.string());
  rivage::flow::WriteFlo((tmp / kPairFlowFile).string(), pair.flow);
  WriteImage((tmp / kPairWarpedFile).string(), pair.warped);
  if (!pair.consistency_map.empty())
    WriteImage((tmp / kPairConsistencyFile).string(), pair.consistency_map);
  if (!pair.mask.empty()) WriteImage((tmp / kPairMaskFile).string(), pair.mask);
  // rename() cannot replace a non-empty folder: an earlier attempt's goes first.
  fs::remove_all(target, ec);
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    throw Error(dir + ": cannot store the pair's files: " + ec.message());
  }
}

std::string AlignmentFilesDir(int64_t alignment) {
  return StringPrintf("alignments/%lld", static_cast<long long>(alignment));
}

void WriteAlignmentFiles(const std::string& dir, const align::CostMatrix& matrix,
                         const std::vector<align::PathCell>& path) {
  OutputFolder out(dir, "compare", /*replace=*/true);
  align::WriteCostMatrixCsv(out.File(kAlignmentMatrixFile), matrix);
  align::WritePathCsv(out.File(kAlignmentPathFile), matrix, path);
  out.Commit();
}

}  // namespace rivage::compare
