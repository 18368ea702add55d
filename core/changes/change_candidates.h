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
// season explains (docs/changes.md). The season moves the colours of the whole scene together
// (leaves, grass, light), so the target is first matched to the reference's colour statistics
// (an affine map per CIELAB channel, over the pair or a window around each pixel). What is left
// is measured so that the flow's local misfit does not count: a pixel's colour and gradient
// residuals are the smallest over small shifts of either image against the other, so content
// the flow put a few pixels off is found nearby while a new or removed object is not. Scored
// on a grid of cells with the pair's own robust statistics (median and MAD of the cells), so
// that a pair registered poorly everywhere does not flood the ranking; cells must lie inside
// the warp (and on the shore mask when one is given). Defaults: the best of the variants
// measured on simulated comparisons with 28 planted changes in view (docs/changes.md).
struct CandidateOptions {
  int cell_px = 16;                  // cell side, pixels of the reference
  double blur_sigma_px = 1.5;        // smoothing before the difference (sub-pixel misfit)
  double min_usable_fraction = 0.5;  // of a cell's pixels on the shore and inside the warp
  // Of a cell's usable pixels, the share that must be consistent (forward–backward check,
  // §6.3); 0 turns the gate off (the default: a new or removed object is where the flow is
  // inconsistent, and the shift tolerance below copes with the misfit; the first version: 0.3).
  double min_consistent_fraction = 0.0;
  // Side of the window of the photometric normalisation, pixels of the reference; 0: one map
  // for the whole pair (the default: a 96 px window did not help, docs/changes.md).
  int photometric_window_px = 0;
  // Tolerance to the flow's misfit: a pixel's colour and gradient residuals are the smallest
  // over shifts of up to this many pixels (in steps of shift_step_px) of either image against
  // the other, the larger of the two directions. 0: the pixel against the same pixel (the
  // first version).
  int shift_radius_px = 16;
  int shift_step_px = 4;
  double colour_weight = 1.0;      // CIELAB distance after the normalisation
  double structure_weight = 1.0;   // difference of the gradient magnitudes
  double descriptor_weight = 0.0;  // dense SIFT residual (L1, SIFT Flow's data term), unshifted
  double z_threshold = 3.5;        // a cell differs beyond the season above this robust z-score
  // ... and when its mean residual exceeds the pair's median cell by this fraction of it: in a
  // pair that differs almost nowhere the cells' spread is tiny, and a z-score alone would make
  // changes of noise.
  double min_excess = 0.5;
  // A region's score: its peak cell z-score times (cells above the threshold)^area_exponent
  // (0: the peak alone, the first version): a change covers several cells, noise one.
  double area_exponent = 0.5;
  int max_per_pair = 5;  // strongest regions kept per pair
  void Check() const;
};
// The name of the first version.
using ChangeCandidateOptions = CandidateOptions;

struct ChangeCandidate {
  int64_t id = 0;      // the project's candidate id (0 before it is stored)
  int pair = -1;       // pair index in the comparison (set by the caller)
  char image = 'a';    // the image the box is in: 'a' (reference; the warp is in its frame)
  cv::Rect bbox;       // pixels of the reference image
  double score = 0.0;  // peak robust z-score of its cells × cells^area_exponent (CandidateOptions)
  int cells = 0;       // cells above the threshold
  Eigen::Vector3d place = Eigen::Vector3d::Constant(NAN);  // local metres (PlaceOfPixel)
  std::string status = "open";  // open, accepted (an annotation was made of it), rejected
};

// reference, warped: 8-bit BGR (or gray) of one size, warped black outside the target.
// consistency: empty or CV_8U (255 consistent). shore_mask: empty or CV_8U (nonzero shore).
// Returns the regions, strongest first.
std::vector<ChangeCandidate> SuggestChanges(const cv::Mat& reference, const cv::Mat& warped,
                                            const cv::Mat& consistency, const cv::Mat& shore_mask,
                                            const CandidateOptions& options);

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
