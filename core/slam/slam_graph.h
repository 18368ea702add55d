#pragma once

#include <vector>

#include "core/geometry/camera_model.h"
#include "core/slam/slam_options.h"
#include "core/slam/slam_types.h"

namespace rivage::slam {

// The variables and measurements of the factor graph (Fig. 6): boat poses x_t and velocities
// v_t per frame, landmarks l_j per feature track, and the gyro bias.
struct SlamGraph {
  CameraModel camera;
  std::vector<SlamFrame> frames;
  std::vector<BoatState> states;  // parallel to frames
  std::vector<FeatureTrack> tracks;
  std::vector<Landmark> landmarks;  // parallel to tracks
  double imu_bias = 0.0;            // rad/s, gyro reading minus true yaw rate
  double compass_turn_gain = 0.0;   // s, compass deviation per rad/s of yaw rate
};

struct SolveStats {
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int landmarks = 0;
  int observations = 0;
  bool usable = false;  // Ceres returned a usable solution
};

// Sets every state from the sensors, as the paper does: pose from GPS (interpolated over
// stale readings) and compass (unwrapped along the survey), the boat level at the water's
// height; velocity and yaw rate from the GPS track and the compass over +-velocity_window_s.
void InitialiseStatesFromSensors(SlamGraph* graph, double velocity_window_s = 5.0);

// Builds the Ceres problem over frames [first, last) and the valid landmarks with at least
// two inlier observations there (only those observations), and solves it with the landmarks
// eliminated first (Schur complement). States, landmarks and bias are updated in place.
SolveStats SolveSlamGraph(const SlamOptions& options, int first, int last, int max_iterations,
                          SlamGraph* graph);

}  // namespace rivage::slam
