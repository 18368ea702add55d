#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/rigid3.h"

namespace rivage {
class Feedback;
}  // namespace rivage

namespace rivage::changes {

// Suggested change candidates (beyond the paper, whose §7 leaves detection to people): the
// places of a registered pair where the reference and the warped target differ more than the
// season explains. The season moves the colours of the whole scene together (leaves, grass,
// light), so the target is first matched to the reference's colour statistics over the
// usable pixels (robust per-channel affine map in CIELAB); what is left is scored on a grid
// of cells with the pair's own robust statistics (median and MAD of the cells), so that a
// pair registered poorly everywhere does not flood the ranking. Cells must lie on the shore
// (mask) and be registered consistently (forward–backward check) for most of their pixels.
struct ChangeCandidateOptions {
  int cell_px = 16;                      // cell side, pixels of the reference
  double blur_sigma_px = 1.5;            // smoothing before the difference (sub-pixel misfit)
  double min_usable_fraction = 0.5;      // of a cell's pixels on the shore and inside the warp
  double min_consistent_fraction = 0.3;  // of a cell's usable pixels that are consistent;
                                         // 0 turns the consistency gate off
  double z_threshold = 3.5;       // a cell differs beyond the season above this robust z-score
  double structure_weight = 1.0;  // weight of the gradient difference beside the colour one
  int max_per_pair = 5;           // strongest regions kept per pair
  void Check() const;
};

struct ChangeCandidate {
  int64_t id = 0;      // the project's candidate id (0 before it is stored)
  int pair = -1;       // pair index in the comparison (set by the caller)
  char image = 'a';    // the image the box is in: 'a' (reference; the warp is in its frame)
  cv::Rect bbox;       // pixels of the reference image
  double score = 0.0;  // peak robust z-score of the region's cells
  int cells = 0;       // cells above the threshold
  Eigen::Vector3d place = Eigen::Vector3d::Constant(NAN);  // local metres (PlaceOfPixel)
  std::string status = "open";  // open, accepted (an annotation was made of it), rejected
};

// reference, warped: 8-bit BGR (or gray) of one size, warped black outside the target.
// consistency: empty or CV_8U (255 consistent). shore_mask: empty or CV_8U (nonzero shore).
// Returns the regions, strongest first.
std::vector<ChangeCandidate> SuggestChanges(const cv::Mat& reference, const cv::Mat& warped,
                                            const cv::Mat& consistency, const cv::Mat& shore_mask,
                                            const ChangeCandidateOptions& options);

// Where a pixel of a frame lies in the world: along its ray, at the median depth of the
// map points (e.g. the SLAM shore map) that project within radius_px of it; at
// fallback_depth_m when none does.
Eigen::Vector3d PlaceOfPixel(const Eigen::Vector2d& pixel, const Rigid3d& world_from_camera,
                             const CameraModel& camera,
                             const std::vector<Eigen::Vector3d>& map_points,
                             double radius_px = 40.0, double fallback_depth_m = 12.0);

// A comparison's candidates, strongest first, with one candidate per place: a place seen by
// consecutive pairs is kept once, in its strongest view (candidates whose places lie within
// merge_distance_m of a stronger one are dropped; those without a place are kept). At most
// `top` (0 = all).
std::vector<ChangeCandidate> RankCandidates(std::vector<ChangeCandidate> candidates,
                                            double merge_distance_m, int top);

}  // namespace rivage::changes
