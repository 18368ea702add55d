#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/survey/frame.h"

namespace rivage::align {

// A coarse-alignment cost matrix (paper Fig. 8): rows are frames of A, columns frames of B,
// values a cost (lower = same place; similarities stored negated), NaN outside the window
// (pairs too far apart by GPS and compass to be compared).
struct CostMatrix {
  std::vector<seq_t> a_seqs;
  std::vector<seq_t> b_seqs;
  std::vector<double> a_times;  // seconds, one per row / column
  std::vector<double> b_times;
  std::vector<float> values;  // row-major, a_seqs.size() x b_seqs.size()

  size_t rows() const { return a_seqs.size(); }
  size_t cols() const { return b_seqs.size(); }
  float at(size_t i, size_t j) const { return values[i * cols() + j]; }
  float& at(size_t i, size_t j) { return values[i * cols() + j]; }
  void Resize(size_t rows, size_t cols) { values.assign(rows * cols, NAN); }
  size_t CountFinite() const;
};

// One cell of a path through the matrix (row of A, column of B).
struct PathCell {
  int i = 0;
  int j = 0;
};

// matrix.csv, for the workstation's heat map: the first line `a_seq\b_seq,B1,B2,...` lists
// B's seqs; then one line per frame of A: its seq, then one value per column, empty outside
// the window. Written whole or not at all.
void WriteCostMatrixCsv(const std::string& path, const CostMatrix& matrix);
// Throws rivage::Error naming the file and line of anything malformed. Times are not stored
// (they are 0 when read back).
CostMatrix ReadCostMatrixCsv(const std::string& path);

// path.csv: `a_seq,b_seq,cost`, one line per path cell in order (cost empty on a window gap).
void WritePathCsv(const std::string& path, const CostMatrix& matrix,
                  const std::vector<PathCell>& cells);
// Reads path.csv back as cells of `matrix`; unknown seqs are errors naming file and line.
std::vector<PathCell> ReadPathCsv(const std::string& path, const CostMatrix& matrix);

}  // namespace rivage::align
