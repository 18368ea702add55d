#pragma once

#include <vector>

#include "core/align/align_options.h"
#include "core/align/cost_matrix.h"
#include "core/util/feedback.h"

namespace rivage::align {

struct MatrixPath {
  std::vector<PathCell> cells;  // in order, i and j strictly increasing
  double mean_cost = 0.0;       // over the cells, window gaps at gap_cost
  double gap_cost = 0.0;
  int gaps = 0;        // cells outside the window the path crosses
  int iterations = 0;  // Dinkelbach iterations run
};

// The path of PathOptions with the lowest mean cost, found exactly: Dinkelbach's method turns
// "minimise the mean" into a few "minimise the sum of (cost - lambda)" problems, each a
// dynamic programme over (cell, length so far capped at min_length). min_length is capped at
// the longest path the matrix holds (min(rows, cols)). Values are row-major; NaN cells are
// gaps. An empty matrix, or one without a finite value, gives an empty path.
MatrixPath FindBestPath(const std::vector<float>& values, int rows, int cols,
                        const PathOptions& options, Feedback* feedback = nullptr);
inline MatrixPath FindBestPath(const CostMatrix& matrix, const PathOptions& options,
                               Feedback* feedback = nullptr) {
  return FindBestPath(matrix.values, static_cast<int>(matrix.rows()),
                      static_cast<int>(matrix.cols()), options, feedback);
}

// The frames of A a path matches, one per row it spans: its own cells, and for the rows a
// (k, 1) step jumps over, the column interpolated between the step's ends. Cells outside the
// window are left out (those frames of A have no counterpart in B within the window).
std::vector<PathCell> RowsOfPath(const MatrixPath& path, const std::vector<float>& values,
                                 int cols);

}  // namespace rivage::align
