#pragma once

#include "core/slam/slam_graph.h"

namespace rivage {

// Classifies the valid landmarks as in paper §6.2: a point below the water plane (z below
// -water_margin_m; the camera sits at z = 0 near the water's height) is a reflection in the
// water; a point farther than sky_distance_m from every camera that saw it, or higher than
// sky_height_m, is sky (clouds, far skyline); the rest is shore. Returns the shore count.
int ClassifyLandmarks(const SlamOptions& options, SlamGraph* graph);

}  // namespace rivage
