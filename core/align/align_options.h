#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/util/feedback.h"

namespace rivage::align {

// The coarse-alignment methods of the paper (§5.1, §5.3) and OpenSeqSLAM's.
enum class AlignMethod { kGps, kSlam, kOrb, kSiftFlow, kSeqSlam, kCnn };

const char* AlignMethodName(AlignMethod method);  // "gps", "slam", "orb", ...
std::optional<AlignMethod> ParseAlignMethod(std::string_view name);
// Appearance methods fill a cost matrix and search a path through it; pose methods take the
// argmin of eq. 1 per frame of A.
bool IsAppearanceMethod(AlignMethod method);

// The best monotone path through a cost matrix (VideoSnapping, Wang et al. 2014, as adapted
// by Naseer et al. 2015): it starts on the matrix's top or left border and ends on its bottom
// or right border (partial overlap), moves by steps (1, 1), (1, k) and (k, 1) for
// 2 <= k <= max_step (local slope, the ratio of the surveys' speeds, within
// [1 / max_step, max_step]), and is ranked by its mean cost over at least min_length cells.
struct PathOptions {
  int max_step = 2;
  int min_length = 10;
  // A cell outside the window (NaN) may be crossed at the cost of this quantile of the
  // matrix's finite costs, so a path survives a short gap in the window.
  double gap_quantile = 0.9;
  int max_iterations = 50;  // Dinkelbach iterations (converges in a handful)
  void Check() const;
};

// Runs SLAM on a survey folder and saves it in <survey>/slam/ (see AlignOptions::run_slam).
using SlamRunner = std::function<void(const std::string& survey_dir, Feedback* feedback)>;

struct AlignOptions {
  AlignMethod method = AlignMethod::kSlam;
  // Surveys subsampled to one frame every step_s seconds (paper: 3 s; the boat's 0.4 m/s
  // makes closer frames redundant). Pose methods subsample A only and search all of B.
  double step_s = 3.0;
  // Only pairs within window_m and window_deg (GPS position, compass + pan view direction)
  // are compared (paper: 20 m and 20 degrees).
  double window_m = 20.0;
  double window_deg = 20.0;

  // Pose methods: a frame of A is matched only when its best frame of B is this close, B
  // being searched at one frame every pose_b_step_s (the SLAM's own automatic step).
  double pose_max_distance_m = 10.0;
  double pose_b_step_s = 0.5;
  // slam: d = |position difference| + shore_weight * |difference of the centroids of the shore
  // points each frame observed| (the "observed shore points" of §5.1). Off by default: on
  // simulated surveys the centroid moves with which points happen to be tracked, and the
  // weight 0.25 matched fewer frames within 3 s than positions alone (docs/alignment.md).
  double slam_shore_weight = 0.0;

  // orb: cross-checked matches among orb_features ORB features per image (704 x 480), a match
  // counting when its Hamming distance is at most orb_max_distance (of 256 bits).
  int orb_features = 500;
  int orb_max_distance = 64;
  // seqslam: thumbnails of seqslam_width x seqslam_height (OpenSeqSLAM: 64 x 32), grey,
  // normalised per seqslam_patch-pixel patch, compared by mean absolute difference.
  int seqslam_width = 64;
  int seqslam_height = 32;
  int seqslam_patch = 8;
  // cnn: a user-supplied network read by OpenCV DNN (ONNX, Caffe .prototxt[+.caffemodel], ...):
  // the output of cnn_layer (empty: the network's output) for a cnn_width x cnn_height input
  // (CaffeNet: 227 x 227, mean subtracted), compared by normalised dot product.
  std::string cnn_model;
  std::string cnn_weights;  // Caffe: the .caffemodel beside a .prototxt model (optional)
  std::string cnn_layer;
  int cnn_width = 227;
  int cnn_height = 227;

  // Features are cached per survey, in <survey>/cache/align/ unless cache_dir is set
  // (one file per method and options). use_cache = false computes everything afresh.
  bool use_cache = true;
  std::string cache_dir;
  int threads = 0;  // 0: all cores

  PathOptions path;
  // slam: called when a survey has no <survey>/slam/; without it that is an error. rivage-cli
  // runs rivage-cli-slam as a child process (the CLI does not link Ceres).
  SlamRunner run_slam;

  void Check() const;
  // The options that change a method's per-image features, for the cache key.
  std::string FeatureKey() const;
};

}  // namespace rivage::align
