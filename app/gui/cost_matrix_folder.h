#pragma once

#include <string>
#include <vector>

#include "core/survey/frame.h"
#include "widgets/plots/cost_matrix_view.h"

namespace rivage {

// A coarse alignment's cost matrix as the matrix panel shows it: rows are frames of the
// reference, columns of the target, named by their seqs.
struct CostMatrixFolder {
  CostMatrix matrix;
  std::vector<seq_t> a_seqs;
  std::vector<seq_t> b_seqs;
};

// Reads `dir`/matrix.csv and, when present, `dir`/path.csv (the files of `rivage-cli align
// --out DIR`, and of a comparison's stored alignment: core/compare/pair_files.h). Throws
// rivage::Error naming the file and line of anything malformed. Any thread.
CostMatrixFolder ReadCostMatrixFolder(const std::string& dir);

}  // namespace rivage
