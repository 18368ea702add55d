#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/align/cost_matrix.h"
#include "core/compare/pair_registration.h"

namespace rivage::compare {

// The bulky results of one registered pair, in a folder of the project's cache: flow.flo
// (Middlebury, A's pixels -> B), warped.png (B's frame warped onto A's), consistency.png
// (255 = forward-backward consistent) and, when there was one, mask.png (the shore mask).
// The folder appears whole or not at all, synced before the pair's row is committed: an
// OutputFolder of "compare" (a folder left by an earlier attempt is replaced).
void WritePairFiles(const std::string& dir, const RegisteredPair& pair);

// The file names inside a pair's folder.
inline constexpr char kPairFlowFile[] = "flow.flo";
inline constexpr char kPairWarpedFile[] = "warped.png";
inline constexpr char kPairConsistencyFile[] = "consistency.png";
inline constexpr char kPairMaskFile[] = "mask.png";

// A stored coarse alignment's cost matrix and path (the workstation's cost-matrix panel), in
// the cache folder AlignmentFilesDir(id) = "alignments/<id>": matrix.csv and path.csv, the
// formats `rivage-cli align` writes (core/align/cost_matrix.h).
std::string AlignmentFilesDir(int64_t alignment);
inline constexpr char kAlignmentMatrixFile[] = "matrix.csv";
inline constexpr char kAlignmentPathFile[] = "path.csv";
// Writes both into `dir` (absolute), whole or not at all (core/util/atomic_output's
// OutputFolder: a folder left by an earlier attempt is replaced).
void WriteAlignmentFiles(const std::string& dir, const align::CostMatrix& matrix,
                         const std::vector<align::PathCell>& path);

}  // namespace rivage::compare
