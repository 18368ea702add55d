#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/landmark_class.h"
#include "core/survey/frame.h"

namespace rivage::slam {

// SLAM outputs read back for display and later steps (coarse alignment, shore mask): the
// optimised trajectory with per-frame reprojection errors, and the classified landmarks.
// Columns are found by their header names (docs/data-formats.md, "SLAM outputs").
struct SlamPoseRow {
  seq_t seq = 0;
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // local ENU metres
  double yaw = 0.0;
  double gps_x = 0.0;
  double gps_y = 0.0;
  int observations = 0;
  double reproj_before_px = 0.0;  // NaN when the frame has no observation
  double reproj_after_px = 0.0;
};

struct SlamLandmarkRow {
  int64_t id = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  LandmarkClass cls = LandmarkClass::kUnknown;  // shore, water or sky (SLAM's rule)
};

struct SlamMap {
  std::string dir;
  std::vector<SlamPoseRow> poses;
  std::vector<SlamLandmarkRow> landmarks;
  // Means over all observations (frames weighted by their observation count).
  double MeanReprojectionBefore() const;
  double MeanReprojectionAfter() const;
};

// The folder where the workstation looks for a survey's SLAM results.
std::string SlamDirOf(const std::string& survey_dir);
bool HasSlamMap(const std::string& slam_dir);
// Throws rivage::Error naming the file and line of anything malformed.
SlamMap ReadSlamMap(const std::string& slam_dir);
// ReadSlamMap's parser on the two files' text already read (`slam_dir` names them in messages).
SlamMap ParseSlamMap(const std::string& slam_dir, std::string_view poses_csv,
                     std::string_view landmarks_csv);
// tracks.csv read back as, per frame seq, the ids of the landmarks it observed (track ids are
// landmark ids; tracks left out of the map appear too: intersect with the landmarks).
std::map<seq_t, std::vector<int64_t>> ReadSlamObservations(const std::string& slam_dir);

}  // namespace rivage::slam
