#pragma once

#include "core/slam/slam_graph.h"

namespace rivage::slam {

// Classifies the valid landmarks by the one rule of paper §6.2 (ClassifyLandmark,
// core/geometry/landmark_class.h, with options.landmarks), the distance being that to the
// nearest camera that saw the point. Returns the shore count.
int ClassifyLandmarks(const SlamOptions& options, SlamGraph* graph);

}  // namespace rivage::slam
