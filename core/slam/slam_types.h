#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/landmark_class.h"
#include "core/geometry/rigid3.h"
#include "core/survey/frame.h"

namespace rivage::slam {

using track_t = int64_t;  // a feature track, and the landmark it becomes

// One frame that SLAM uses: the sensor readings that initialise and constrain its pose.
struct SlamFrame {
  frame_t frame_index = 0;  // in the survey
  seq_t seq = 0;
  double t = 0.0;
  double gps_x = 0.0;  // local metres
  double gps_y = 0.0;
  bool has_gps = true;        // false when the GPS reading repeats the previous one (stale)
  double compass_yaw = 0.0;   // ENU radians
  double imu_yaw_rate = 0.0;  // rad/s
  double pan = 0.0;
  double tilt = 0.0;
  int segment = 0;  // tracks never cross segments (pan changes, gaps)
};

// The boat's state at one frame, as the factor graph estimates it.
//   pose = (x, y, z, roll, pitch, yaw): world_from_boat = Rz(yaw) Ry(pitch) Rx(roll), origin at
//          (x, y, z) in the local ENU frame (boat frame x forward, y port, z up; the camera
//          sits at the boat's origin, symphony_pose.h).
//   velocity = (vx, vy, vz, wx, wy, wz): linear and angular velocity in the boat frame.
struct BoatState {
  double pose[6] = {0, 0, 0, 0, 0, 0};
  double velocity[6] = {0, 0, 0, 0, 0, 0};

  double x() const { return pose[0]; }
  double y() const { return pose[1]; }
  double yaw() const { return pose[5]; }
};

Eigen::Matrix3d WorldFromBoatRotation(double roll, double pitch, double yaw);
Rigid3d WorldFromBoat(const BoatState& state);
Rigid3d WorldFromCamera(const BoatState& state, double pan, double tilt);

// One tracked feature in one frame; `frame` indexes the SlamFrame list.
struct TrackObservation {
  int frame = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // distorted image pixels, full resolution
};

struct FeatureTrack {
  track_t id = 0;
  std::vector<TrackObservation> observations;  // in frame order
};

// Why a landmark was left out of the map.
enum class LandmarkStatus {
  kValid = 0,
  kShortTrack,    // fewer than min_track_length observations
  kLowParallax,   // rays nearly parallel: depth undetermined (often the sky)
  kBehindCamera,  // or closer than min_depth_m / farther than max_depth_m
  kLargeError,    // mean reprojection error above the threshold
};
const char* LandmarkStatusName(LandmarkStatus status);

struct Landmark {
  track_t id = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // local ENU metres
  LandmarkStatus status = LandmarkStatus::kValid;
  LandmarkClass cls = LandmarkClass::kShore;
  // Per observation of the track: false once dropped as an outlier.
  std::vector<bool> inlier;
};

}  // namespace rivage::slam
