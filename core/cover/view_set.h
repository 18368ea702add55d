#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/align/alignment.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/survey.h"
#include "core/util/feedback.h"

namespace rivage::cover {

// The minimum view set of paper §6.1 (docs/viewset.md). The paper's values are d and ε; the
// paper gives no number for the others, whose defaults are argued in docs/viewset.md.
struct ViewSetOptions {
  // The boat keeps this distance to the shore: a pose observes the shore cells whose centre
  // lies between d - ε and d + ε from it, inside its horizontal field of view (paper: d = 10 m,
  // ε = 1 m).
  double shore_distance_m = 10.0;
  double shore_thickness_m = 1.0;
  // Side of the square cells the shore is rasterised into. 1 m: the arc (2ε thick) is two
  // cells across, and a cell is about what 13 px of a 704-px image show at 10 m.
  double cell_size_m = 1.0;
  // A cell is shore when it holds at least this many SLAM shore landmarks.
  int min_landmarks_per_cell = 1;
  // Without SLAM, the shore line is each camera's optical axis taken d metres out; consecutive
  // points of a survey closer than this are joined by a line of cells (no holes between frames).
  double shore_line_max_gap_m = 3.0;
  // Likely motion blur: |IMU yaw rate| above this (rad/s). 0.1 rad/s smears a 1/30 s exposure
  // by about 2.5 px at the full 704-px size (fx = 759 px).
  double max_yaw_rate = 0.1;
  // Similar view (paper §6.1): camera positions at most this far apart...
  double max_position_distance_m = 5.0;
  // ...and the points where both optical axes meet the shore (d out along the axis) at most
  // this far apart: about half of the ~10 m of shore an image shows at d.
  double max_axis_distance_m = 5.0;
  // What a pair covers. false (the paper's Fig. 14): the cells A's image sees that survey B
  // sees too, from any of its accepted poses; the similar-view test vouches for B's image.
  // true: only the cells both images of the pair see (stricter: ±ε arcs of two poses a GPS
  // error apart overlap little).
  bool pair_sees_both = false;
  // Use the SLAM poses (seq-matched; others keep the survey's own) when a SlamMap is given.
  bool use_slam_poses = true;
  void Check() const;
};

// Why a candidate pair of the alignment was left out (the first reason that applies, in
// this order). Counted per pair.
struct ViewSetRejections {
  int unknown_frame = 0;    // a_seq or b_seq not in its survey (bad input)
  int camera_moving = 0;    // pan in transition or tilt not set (kFlagCameraMoving, kFlagTiltUnset)
  int image_missing = 0;    // no image to register
  int motion_blur = 0;      // |omega| > max_yaw_rate in either frame
  int far_positions = 0;    // camera positions > max_position_distance_m apart
  int far_axes = 0;         // axis-shore points > max_axis_distance_m apart
  int no_common_shore = 0;  // similar view, but no shore cell seen by both
  int Total() const {
    return unknown_frame + camera_moving + image_missing + motion_blur + far_positions + far_axes +
           no_common_shore;
  }
};

// One chosen pair, in A's order.
struct ViewPair {
  seq_t a_seq = 0;
  seq_t b_seq = 0;
  frame_t a_frame = 0;  // indices in Survey::frames
  frame_t b_frame = 0;
  int cells = 0;      // shore cells both images see
  int new_cells = 0;  // of which not yet covered when the greedy pass chose it
};

// A raster cell of the shore, for display and tests.
struct ShoreCell {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // local metres (east, north)
  bool seen_by_a = false;  // by some accepted pose of A (every frame, aligned or not)
  bool seen_by_b = false;
  bool coverable = false;  // seen by both images of some similar-view pair
  bool covered = false;    // seen by both images of a selected pair
};

struct ViewSet {
  std::vector<ViewPair> pairs;  // the selection, in A's frame order
  int candidates = 0;           // pairs in the alignment
  ViewSetRejections rejected;
  int accepted = 0;  // candidates left after the rejections
  std::vector<ShoreCell> shore;
  int shore_cells = 0;   // cells of the rasterised shore
  int seen_a_cells = 0;  // seen by some accepted pose of A
  int seen_b_cells = 0;
  int covisible_cells = 0;  // seen by both surveys (the paper's "co-visible shore")
  int covered_cells = 0;    // seen by a selected pair
  // covered / co-visible (0 when nothing is co-visible): the part of the shore that both
  // surveys see which the selection lets a person compare.
  double coverage = 0.0;
  std::string shore_source_a;  // "slam" (shore landmarks) or "poses" (axis line)
  std::string shore_source_b;
  double time_s = 0.0;
};

// Selects the minimum view set of the pairs of `alignment` (frames of a, frames of b).
// slam_a / slam_b may be null (no SLAM: the shore line from the poses). Throws rivage::Error
// for bad options or an alignment whose frames are all unknown; rivage::Cancelled when cancelled.
ViewSet SelectViewSet(const Survey& a, const slam::SlamMap* slam_a, const Survey& b,
                      const slam::SlamMap* slam_b, const align::Alignment& alignment,
                      const ViewSetOptions& options, Feedback* feedback);

// What one camera sees of the ground plane: its position and the horizontal directions of
// its optical axis and of its image's left and right edges (unit vectors, local east-north).
struct CameraFootprint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  Eigen::Vector2d left_edge = Eigen::Vector2d::UnitX();
  Eigen::Vector2d right_edge = Eigen::Vector2d::UnitX();
  // Where the optical axis meets a shore `distance` metres out.
  Eigen::Vector2d AxisPoint(double distance) const { return position + distance * axis; }
};

// The camera's footprint for a frame: position and yaw from `slam_pose` when not null, the
// camera angles from the frame, the field of view from the survey's camera model.
CameraFootprint FootprintOf(const Survey& survey, const Frame& frame,
                            const slam::SlamPoseRow* slam_pose);

// Whether a point lies on the footprint's arc [d - ε, d + ε] inside its field of view.
bool OnArc(const CameraFootprint& footprint, const Eigen::Vector2d& point,
           const ViewSetOptions& options);

}  // namespace rivage::cover
