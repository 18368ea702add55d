#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/slam/frame_selection.h"
#include "core/slam/slam_graph.h"
#include "core/util/feedback.h"

namespace rivage::slam {

// Everything SLAM produces for one survey.
struct SlamResult {
  SlamGraph graph;                        // optimised states and landmarks (with classes)
  std::vector<BoatState> initial_states;  // from the sensors, as the optimisation started
  // Per used frame: inlier observations of valid landmarks and their mean reprojection
  // error (px) before and after optimisation (NaN where a frame has none): Fig. 7.
  std::vector<int> frame_observations;
  std::vector<double> frame_error_before;
  std::vector<double> frame_error_after;
  // Means over every inlier observation of every valid landmark (the same set before and
  // after). "Before": each landmark triangulated from its own track with the sensor poses.
  double reproj_before_px = 0.0;
  double reproj_after_px = 0.0;
  int observations = 0;
  int outlier_observations = 0;  // of valid landmarks, dropped as > max_observation_error_px
  int landmarks_valid = 0;
  std::map<std::string, int> landmarks_dropped;  // reason -> tracks left out of the map
  std::map<std::string, int> landmark_classes;   // class -> valid landmarks
  int windows = 0;
  int solver_iterations = 0;
  struct Solve {
    int first_frame, last_frame, iterations, landmarks, observations;
    double seconds;
  };
  std::vector<Solve> solves;  // in order: windows, then global rounds
  double optimisation_s = 0.0;
};

// The back end: the factor graph over given frames and tracks, initialised from the sensors,
// solved in overlapping windows (when longer than options.window_frames) and then globally,
// with degenerate landmarks and outlier observations dropped between rounds.
SlamResult OptimiseSlam(const CameraModel& camera, std::vector<SlamFrame> frames,
                        std::vector<FeatureTrack> tracks, const SlamOptions& options,
                        Feedback* feedback);

struct TrackingStats {
  int images_tracked = 0;
  int images_unreadable = 0;
  // Why each unreadable image was skipped: the reader's message, which names the file.
  std::vector<std::string> unreadable_messages;
  double tracking_s = 0.0;
};

// The front end over a survey's images (8-bit grayscale, full resolution), frame by frame.
std::vector<FeatureTrack> TrackSurveyFeatures(const Survey& survey,
                                              const std::vector<SlamFrame>& frames,
                                              const TrackerOptions& options, Feedback* feedback,
                                              TrackingStats* stats);

}  // namespace rivage::slam
