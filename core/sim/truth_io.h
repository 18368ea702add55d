#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/rigid3.h"
#include "core/survey/frame.h"

namespace rivage {

// Ground truth written by the simulator beside a survey, under <survey>/truth/
// (docs/data-formats.md, "Simulated surveys: ground truth").

// The true state of one frame. world_from_camera is exactly
// SymphonyWorldFromCamera(boat_x, boat_y, boat_yaw, pan, tilt): the pose the importer derives
// from the true (noise-free) values of image_auxilliary.csv's columns.
struct TruthPose {
  seq_t seq = 0;
  double t = 0.0;
  Rigid3d world_from_camera;
  double boat_x = 0.0, boat_y = 0.0, boat_yaw = 0.0, pan = 0.0, tilt = 0.0;
};

// An edit of the world between dates (a cut branch, a removed treetop, a boat that appears,
// a bench that goes, a tree that falls into the water), with where it is.
struct TruthChange {
  int id = 0;
  std::string kind;  // cut_branch, removed_treetop, new_object, removed_object, fallen_tree
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // local metres
  double radius = 0.0;                                 // extent around position, metres
  long day = 0;            // days since 1970-01-01 from which the change is in the world
  bool in_effect = false;  // whether this survey was recorded after the change
};

// A sample of true 3D points seen by a frame (a regular pixel grid; sky and water omitted).
struct TruthPoint {
  seq_t seq = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();
  double depth = 0.0;  // camera z of the point, metres
};

// What the simulator knows about one survey: enough to rebuild its world exactly
// (seed, date, time, weather, image scale) plus the true poses and the changes.
struct SurveyTruth {
  std::vector<TruthPose> poses;      // one per row of image_auxilliary.csv, same order
  double water_level_z = 0.0;        // water surface height in the local frame (camera at z = 0)
  uint64_t seed = 0;                 // world seed
  std::string date;                  // YYYY-MM-DD
  double start_hour = 12.0;          // local solar time of the first frame, hours
  double overcast = 0.0;             // 0 clear .. 1 overcast
  double image_scale = 1.0;          // 1 full 704x480, 0.5 half size
  std::vector<TruthChange> changes;  // every change of the world, dated

  // Index of the pose with this seq, or -1.
  int FindSeq(seq_t seq) const;
};

// Whether <survey_dir>/truth/poses.csv exists.
bool HasSurveyTruth(const std::string& survey_dir);
// Reads truth/poses.csv, truth/scene.txt and truth/changes.csv. Throws rivage::Error naming
// the file and line on malformed content.
SurveyTruth LoadSurveyTruth(const std::string& survey_dir);
// Reads truth/points.csv (large; not read by LoadSurveyTruth).
std::vector<TruthPoint> LoadTruthPoints(const std::string& survey_dir);
// The parsers of the two above on text already read; `truth_dir` and `path` name the files in
// messages, and an absent scene.txt or changes.csv is std::nullopt.
SurveyTruth ParseSurveyTruth(const std::string& truth_dir, std::string_view poses_csv,
                             std::optional<std::string_view> scene_txt,
                             std::optional<std::string_view> changes_csv);
std::vector<TruthPoint> ParseTruthPoints(std::string_view points_csv, const std::string& path);

// Writers (the simulator's side); create <survey_dir>/truth/ as needed.
void WriteSurveyTruth(const std::string& survey_dir, const SurveyTruth& truth);
void WriteTruthPoints(const std::string& survey_dir, const std::vector<TruthPoint>& points);

}  // namespace rivage
