#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/align/cost_matrix.h"

namespace rivage::align {

// The cost matrix as a heat map (paper Fig. 8): rows = frames of A downwards, columns = frames
// of B rightwards; low cost dark red, high cost dark blue (colours spread over the 2nd-98th
// percentiles of the finite costs), pairs outside the window white, the path black. Each cell
// is drawn as an s x s block, s the largest integer keeping the longer side <= max_side (at
// least 1). 8-bit BGR.
cv::Mat RenderCostMatrix(const CostMatrix& matrix, const std::vector<PathCell>& path,
                         int max_side = 1024);

}  // namespace rivage::align
