#pragma once

#include <vector>

#include "core/geometry/camera_model.h"
#include "core/slam/slam_types.h"
#include "core/slam/truth_metrics.h"

namespace rivage::slam::synthetic {

// A synthetic survey with known truth, without images, for tests and benchmarks: the boat runs 10 m
// off a shore of random 3D points (trunks, bushes, a few buildings farther back) looking starboard,
// and the tracks are the points' projections with pixel noise, cut into pieces as KLT would. The
// sensors get the paper's noise: GPS correlated over seconds (sigma 1 m) with one biased stretch,
// compass sigma 1.5 deg with one 8 deg deviation, gyro bias 0.5 deg/s + 1 deg/s.
struct SyntheticSurveyOptions {
  int frames = 150;
  double dt = 1.0;
  double speed = 0.4;
  int points = 1500;
  double pixel_noise = 0.5;
  int max_track_length = 25;
  double gps_sigma = 1.0;
  double gps_correlation_s = 5.0;
  double compass_sigma_deg = 1.5;
  bool sensor_outliers = true;  // the biased GPS stretch and the compass deviation
  unsigned seed = 7;
};

struct SyntheticSurvey {
  CameraModel camera;
  std::vector<SlamFrame> frames;
  std::vector<FeatureTrack> tracks;
  std::vector<BoatState> truth_states;
  std::vector<TruthBoatPose> truth;
  std::vector<Eigen::Vector3d> points;
};

SyntheticSurvey MakeSyntheticSurvey(const SyntheticSurveyOptions& options);

}  // namespace rivage::slam::synthetic
