#pragma once

#include <vector>

#include "core/slam/survey_slam.h"

namespace rivage::slam {

// The true boat pose of one frame (from a simulator), matched to used frames by seq.
struct TruthBoatPose {
  seq_t seq = 0;
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

// RMSE against truth over every used frame that has a true pose: the optimised trajectory
// and, for comparison, the raw sensors (GPS position and compass heading).
struct TruthMetrics {
  int frames = 0;          // used frames with a true pose
  int frames_missing = 0;  // used frames without one
  double position_rmse_m = 0.0;
  double heading_rmse_deg = 0.0;
  double gps_rmse_m = 0.0;
  double compass_rmse_deg = 0.0;
  double position_max_m = 0.0;
  double heading_max_deg = 0.0;
};

TruthMetrics EvaluateAgainstTruth(const SlamResult& result,
                                  const std::vector<TruthBoatPose>& truth);

}  // namespace rivage::slam
