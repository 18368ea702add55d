#include "app/gui/cost_matrix_folder.h"

#include "core/align/cost_matrix.h"
#include "core/util/file.h"

namespace rivage {

CostMatrixFolder ReadCostMatrixFolder(const std::string& dir) {
  const align::CostMatrix read = align::ReadCostMatrixCsv(JoinPath(dir, "matrix.csv"));
  const std::string path_csv = JoinPath(dir, "path.csv");
  std::vector<align::PathCell> path;
  if (FileExists(path_csv)) path = align::ReadPathCsv(path_csv, read);
  CostMatrixFolder folder;
  folder.matrix.a_frames = static_cast<int>(read.rows());
  folder.matrix.b_frames = static_cast<int>(read.cols());
  folder.matrix.cost = read.values;
  for (const align::PathCell& cell : path) folder.matrix.path.emplace_back(cell.i, cell.j);
  folder.a_seqs = read.a_seqs;
  folder.b_seqs = read.b_seqs;
  return folder;
}

}  // namespace rivage
