#include "core/compare/pair_files.h"

#include "core/flow/flo_io.h"
#include "core/util/atomic_output.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/image_io.h"
#include "core/util/text.h"

namespace rivage::compare {

void WritePairFiles(const std::string& dir, const RegisteredPair& pair) {
  // Always replaced: the folder is the cache of a pair being (re)stored, never user data.
  OutputFolder folder(dir, "compare", /*replace=*/true);
  flow::WriteFlo(folder.File(kPairFlowFile), pair.flow);
  WriteImage(folder.File(kPairWarpedFile), pair.warped);
  if (!pair.consistency_map.empty())
    WriteImage(folder.File(kPairConsistencyFile), pair.consistency_map);
  if (!pair.mask.empty()) WriteImage(folder.File(kPairMaskFile), pair.mask);
  folder.Commit();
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
